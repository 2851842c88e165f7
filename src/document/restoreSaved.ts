// Reading the autosaved document back: its stored text (autosave.ts) through parseDocument. A module of
// its own because the validator behind parseDocument is a chunk loaded only when something is saved.
import { AUTOSAVE_KEY, readSaved, type StorageLike } from './savedText';
import { parseDocument } from './schema';
import type { PathDocument } from './types';

export type Restored =
  /** Nothing saved yet. */
  | { kind: 'none' }
  /** `text` is the stored text it was read from. */
  | { kind: 'restored'; doc: PathDocument; text: string }
  /** Something is saved but it is not a valid document; `message` is for the user, `text` is what is saved. */
  | { kind: 'corrupt'; message: string; text: string }
  /** Storage cannot be read at all; `error` is what reading it threw (storageWarning words it for the user). */
  | { kind: 'unavailable'; error: unknown }
  /** What is saved could not be read here (its reader could not be loaded); `message` is for the user. */
  | { kind: 'unavailable'; message: string };

/** Reads the stored text `text` of the autosaved document. */
export function restoreText(text: string): Restored {
  const result = parseDocument(text);
  if (result.ok) return { kind: 'restored', doc: result.doc, text };
  return {
    kind: 'corrupt',
    message: `The autosaved document could not be restored, so Pathlab starts with an empty path. ${result.error}`,
    text,
  };
}

/** Reads the autosaved document. Never throws. */
export function restoreSaved(getStorage: () => StorageLike, key = AUTOSAVE_KEY): Restored {
  const saved = readSaved(getStorage, key);
  return saved.kind === 'text' ? restoreText(saved.text) : saved;
}
