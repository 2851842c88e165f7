// What Import and Share link do: read a chosen or dropped file (size, UTF-8, then parseDocument's halves,
// readJson and readValue) and open it, or make a share link and put it on the clipboard and in the Share URL
// box. Loaded on first use by src/ui/persistence.ts, which builds the controls and keeps the rules every
// arrival follows (claim, file the current work in Recent, load).
import { MAX_DOCUMENT_BYTES, overSizeLimit, type PathDocument, type Store } from '../document';
import { readJson, readValue } from '../document/schema';
import { FRAME_MS } from '../path/pathStore';
import type { MessageLevel } from './panelTypes';

/** Links longer than this may be cut by chat apps and some browsers, characters. */
const LONG_LINK = 32_000;

/** What the actions work with: persistence.ts's store, alert and arrival rules, and the share controls. */
export interface FileActionContext {
  readonly store: Store;
  readonly say: (text: string, level: MessageLevel) => void;
  /** Claims the document for a new arrival; the check is true while it is still the newest. */
  readonly claim: () => () => boolean;
  /** Files the current work in Recent: '' when kept, else a sentence (with a leading space) saying why not. */
  readonly filed: () => string;
  /** Commits `doc` as the document; true when the store took it. */
  readonly load: (doc: PathDocument, undoable: boolean) => boolean;
  readonly shareOut: HTMLInputElement;
  readonly shareRow: HTMLElement;
  /** The share-link codec, loaded on first use (null, with a message, when it could not be). */
  readonly loadShare: () => Promise<typeof import('../document/share') | null>;
}

/**
 * Resolves in a task after the next frame (not in its animation-frame callbacks, whose work would delay that
 * frame's paint), or after 100 ms in a page that draws none (a background tab).
 */
const nextFrame = (): Promise<void> =>
  new Promise((resolve) => {
    requestAnimationFrame(() => {
      setTimeout(resolve, 0);
    });
    setTimeout(resolve, 100);
  });

/**
 * Opens JSON text as the document (an undoable commit); false, with a message, when it is invalid. The JSON's
 * parse and its validation (parseDocument's halves), when longer than a frame (a large document, tens of ms
 * each), are each followed by a frame, so that they and the commit's first slice of work (PathStore) are
 * drawn into gaps between frames of their own.
 */
export async function importText(text: string, source: string, c: FileActionContext): Promise<boolean> {
  const current = c.claim();
  /** Waits for a frame after work begun at `began` that took longer than one; false when claimed meanwhile. */
  const breathe = async (began: number): Promise<boolean> => {
    if (performance.now() - began > FRAME_MS) await nextFrame();
    return current();
  };
  let began = performance.now();
  const json = readJson(text);
  if (json.ok && !(await breathe(began))) return false;
  began = performance.now();
  const result = json.ok ? readValue(json.value) : json;
  if (!result.ok) {
    c.say(`${source} was not opened: ${result.error} Your path is unchanged.`, 'error');
    return false;
  }
  if (!(await breathe(began))) return false;
  const note = c.filed();
  if (!c.load(result.doc, true)) return false;
  const n = result.doc.points.length;
  c.say(`Opened ${source}: ${n} point${n === 1 ? '' : 's'}. Undo brings back the previous path.${note}`, 'info');
  return true;
}

/** Reads `file` and opens it, unless a newer arrival (`current` false) came first. */
export async function importFile(file: File, current: () => boolean, c: FileActionContext): Promise<void> {
  if (!current()) return;
  const { say } = c;
  const source = `“${file.name}”`;
  if (file.size > MAX_DOCUMENT_BYTES) {
    say(`${source} was not opened: the file is ${overSizeLimit(file.size)}. Your path is unchanged.`, 'error');
    return;
  }
  let bytes: ArrayBuffer;
  try {
    bytes = await file.arrayBuffer();
  } catch (e) {
    if (!current()) return;
    say(
      `${source} could not be read (${e instanceof Error ? e.message : String(e)}). Your path is unchanged.`,
      'error',
    );
    return;
  }
  if (!current()) return;
  let text: string;
  try {
    // Strict: invalid bytes are refused, not replaced by U+FFFD (which would also inflate the size).
    text = new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    const size = file.size.toLocaleString('en-US');
    say(`${source} was not opened: it is not UTF-8 text (${size} bytes). Your path is unchanged.`, 'error');
    return;
  }
  await importText(text, source, c);
}

/** Makes a share link of `doc`, shows it in the Share URL box and copies it to the clipboard where allowed. */
export async function share(doc: PathDocument, c: FileActionContext): Promise<void> {
  const codec = await c.loadShare();
  if (!codec) return;
  const url = new URL(window.location.href);
  url.hash = (await codec.encodeShareHash(doc)).slice(1);
  const link = url.href;
  c.shareOut.value = link;
  c.shareRow.hidden = false;
  let copied = false;
  try {
    await navigator.clipboard.writeText(link);
    copied = true;
  } catch {
    // Clipboard denied (permissions, insecure context): the Share URL box still has the link.
  }
  const long =
    link.length > LONG_LINK
      ? ` It is ${link.length.toLocaleString('en')} characters long; some apps cut links that long, so for a big path Export JSON is safer.`
      : '';
  c.say(
    copied
      ? `Share link copied to the clipboard.${long}`
      : `Copy the share link from the Share URL box (this page may not use the clipboard).${long}`,
    long ? 'warning' : 'info',
  );
}
