// Saving a file from the page: a Blob behind an object URL, clicked through an <a download>.

/** Object URLs live this long after the click, ms: enough for the browser to start the download. */
const REVOKE_AFTER_MS = 60_000;

/** Offers `blob` to the user as a file named `filename`. */
export function downloadBlob(blob: Blob, filename: string): void {
  const url = URL.createObjectURL(blob);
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
