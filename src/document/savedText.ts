/**
 * @file The autosaved document's stored text, read before the page is built (restoreSaved.ts then reads
 * the document in it), and the user-facing text for a storage failure. Apart from autosave.ts, which
 * writes, so that reading needs none of the writing code.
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
  /** Storage cannot be read at all; `message` is for the user. */
  | { kind: 'unavailable'; message: string };

const KEEP_WORK = 'Your work stays in this tab only: use Export JSON to keep it.';

function errorName(e: unknown): string {
  return typeof e === 'object' && e !== null && 'name' in e ? String(e.name) : 'Error';
}

function isQuotaError(e: unknown): boolean {
  if (typeof e !== 'object' || e === null) return false;
  const { name, code } = e as { name?: unknown; code?: unknown };
  // 22: Chromium/WebKit legacy code; 1014 and NS_ERROR_DOM_QUOTA_REACHED: Firefox.
  return name === 'QuotaExceededError' || name === 'NS_ERROR_DOM_QUOTA_REACHED' || code === 22 || code === 1014;
}

/** The user-facing text for a storage failure. */
export function storageWarning(e: unknown): string {
  if (isQuotaError(e)) {
    return (
      'Autosave failed: the browser’s storage for this site is full, so your latest changes are not saved. ' + KEEP_WORK
    );
  }
  return `Autosave is off: this browser does not let Pathlab use storage here (${errorName(e)}). ${KEEP_WORK}`;
}

/**
 * The stored text of the autosaved document, not yet read (restoreSaved.ts reads it: the validator is not
 * needed when nothing is saved). Never throws.
 */
export function readSaved(getStorage: () => StorageLike, key = AUTOSAVE_KEY): Saved {
  let text: string | null;
  try {
    text = getStorage().getItem(key);
  } catch (e) {
    return { kind: 'unavailable', message: storageWarning(e) };
  }
  return text === null ? { kind: 'none' } : { kind: 'text', text };
}
