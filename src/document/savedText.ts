/**
 * @file The autosaved document's stored text, read before the page is built (restoreSaved.ts then reads
 * the document in it). Apart from autosave.ts, which writes and words a storage failure for the user, so that
 * reading needs none of that code.
 */

/** The part of the Web Storage API that autosave uses. */
export interface StorageLike {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
}

/** The localStorage key of the autosaved document (the schema version is inside the value). */
export const AUTOSAVE_KEY = 'pathlab.document';

/** What is stored under the autosave key, unread. */
export type Saved =
  /** Nothing saved yet. */
  | { kind: 'none' }
  /** The stored text, to be read by restoreSaved.ts. */
  | { kind: 'text'; text: string }
  /**
   * Storage cannot be read at all; `error` is what reading it threw (storageWarning words it for the user, once
   * the page shows it: the words are not needed to open the page).
   */
  | { kind: 'unavailable'; error: unknown };

/**
 * The stored text of the autosaved document, not yet read (restoreSaved.ts reads it: the validator is not
 * needed when nothing is saved). Never throws.
 */
export function readSaved(getStorage: () => StorageLike, key = AUTOSAVE_KEY): Saved {
  let text: string | null;
  try {
    text = getStorage().getItem(key);
  } catch (e) {
    return { kind: 'unavailable', error: e };
  }
  return text === null ? { kind: 'none' } : { kind: 'text', text };
}
