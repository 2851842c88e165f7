// Saving a file from the page: a Blob behind an object URL, clicked through an <a download>, under the name
// exportFileName gives it. A browser's own Save dialog, if the user cancels it, tells the page nothing;
// what the page can see failing (the file cannot be made: out of memory or disk space, the object URL
// refused) is thrown as an Error with a message for the user, and the callers show it in the alert region.
import { exportFileName } from './exportFileName';

/** Object URLs live this long after the click, ms: enough for the browser to start the download. */
const REVOKE_AFTER_MS = 60_000;

/** Which file to save: its kind and extension (`pathlab-<what>-<date>.<extension>`), dated today unless given. */
export interface ExportName {
  readonly what: string;
  readonly extension: string;
  readonly date?: Date;
}

/** A file that could not be saved; its message names the file and says why, for the user. */
export class DownloadError extends Error {
  override name = 'DownloadError';
}

/** What went wrong, as a clause: the error's message without its full stop. */
const detail = (e: unknown): string => (e instanceof Error ? e.message : String(e)).replace(/\.$/, '');

/**
 * Offers `blob` (or what `make` returns) to the user as `pathlab-<what>-<date>.<extension>` and returns that
 * name.
 * @throws DownloadError “… was not saved: …” when the file cannot be made or handed to the browser.
 */
export function downloadBlob(blob: Blob | (() => Blob), name: ExportName): string {
  const filename = exportFileName(name.what, name.extension, name.date);
  let url: string;
  try {
    url = URL.createObjectURL(typeof blob === 'function' ? blob() : blob);
  } catch (e) {
    throw new DownloadError(
      `“${filename}” was not saved: the browser could not make the file (${detail(e)}); it may be out of memory or disk space. Your path is unchanged.`,
    );
  }
  const a = document.createElement('a');
  a.href = url;
  a.download = filename;
  a.rel = 'noopener';
  a.hidden = true;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => {
    URL.revokeObjectURL(url);
  }, REVOKE_AFTER_MS);
  return filename;
}

/** The canvas as a PNG blob; rejects when the browser cannot encode it. */
export function canvasPng(canvas: HTMLCanvasElement): Promise<Blob> {
  return new Promise((resolve, reject) => {
    canvas.toBlob((blob) => {
      if (blob) resolve(blob);
      else reject(new Error('The browser could not encode the canvas as PNG.'));
    }, 'image/png');
  });
}
