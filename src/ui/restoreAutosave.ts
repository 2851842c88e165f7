// Reading the autosaved document before the page is built, and opening a document that comes in. main.ts
// builds the page once the save is read, so the first frame shows the restored path; the rest of keeping
// work (autosave, the File section, share links, Recent) is in persistence.ts, loaded after that frame.
import type { PathDocument, Store } from '../document';
import { readSaved } from '../document/savedText';
import type { Restored } from '../document/restoreSaved';
import type { VersionStorage } from '../document/versions';
import { loadFailure } from './onFirstUse';

/** The autosaved document's reader (parseDocument and its validator): a chunk of its own. */
type Reader = typeof import('../document/restoreSaved');
let reader: Reader | null = null;

/** Loads the reader (once). */
export const loadReader = async (): Promise<Reader> => (reader ??= await import('../document/restoreSaved'));

/** The reader, or null while it has not been loaded. */
export const loadedReader = (): Reader | null => reader;

export const localStorageOf = (): VersionStorage => window.localStorage;

/**
 * Reads the autosaved document. The reader is fetched only when something is saved (and `whileReading` is
 * called then, before it is fetched, so that what the saved path will need can be fetched alongside). When
 * it cannot be fetched, the result is `unavailable`: autosave stays off, so the save it could not read is
 * never overwritten.
 */
export async function restoreAutosave(
  getStorage: () => VersionStorage = localStorageOf,
  whileReading?: () => void,
): Promise<Restored> {
  const saved = readSaved(getStorage);
  if (saved.kind !== 'text') return saved;
  whileReading?.();
  try {
    return (await loadReader()).restoreText(saved.text);
  } catch (error) {
    return {
      kind: 'unavailable',
      message: `Autosave is off: ${loadFailure('the reader of your autosaved path', error)} Until then your saved path is not overwritten; use Export JSON to keep new work.`,
    };
  }
}

/**
 * Commits `doc` as the document (an undoable step when `undoable`) and calls `onLoad` once it is current;
 * true when the store took it (the editor may refuse a document). A large document becomes current once its
 * geometry is computed (src/path's store): `onLoad` runs then, unless another document came first.
 */
export function openDocument(store: Store, doc: PathDocument, undoable: boolean, onLoad?: () => void): boolean {
  store.endMerge();
  store.commit(doc, { undoable, change: { kind: 'all' } });
  store.endMerge();
  if (store.doc === doc) {
    onLoad?.();
    return true;
  }
  if (store.pending !== doc) return false;
  const stop = store.subscribe((current) => {
    stop();
    if (current === doc) onLoad?.();
  });
  return true;
}
