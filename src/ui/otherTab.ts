// Two tabs on one path: when another tab of this site saves, the `storage` event (fired in every other
// tab of the origin, HTML § 12.2.1) tells this one, and the File section offers a choice: load the newer
// document (this tab's work is filed in Recent first) or keep this tab's (the other's is filed in Recent).
// Nothing happens silently: until the user chooses, the autosave still keeps the other tab's text in
// Recent before it overwrites it (see keepForeign in autosave.ts). This module is a chunk of its own,
// loaded by listenForOtherTabs (otherTabListener.ts) when another tab first saves.
import { serialize, type PathDocument, type Store } from '../document';
import { parseDocument } from '../document/schema';
import { fileVersion, type VersionStorage } from '../document/versions';
import type { FileSection } from './fileSection';

export interface OtherTabOptions {
  store: Store;
  getStorage: () => VersionStorage;
  /** The prompt was shown or updated. */
  onNewer(): void;
  /** The user chose the other tab's document. */
  loadNewer(doc: PathDocument): void;
  /** The user kept this tab's document; `why` is null when the other one was kept in Recent, else why not. */
  keepMine(why: string | null): void;
  signal: AbortSignal;
}

export interface OtherTabs {
  /** Another tab saved `text` (the autosave key's new value): offer it, or hide the offer when it is ours. */
  saved(text: string): void;
}

function when(): string {
  return new Date().toLocaleTimeString([], { hour: '2-digit', minute: '2-digit', second: '2-digit' });
}

/** Runs the prompt in `prompt` (FileSection.otherTab) for the other tabs' saves it is given. */
export function createOtherTabs(prompt: FileSection['otherTab'], options: OtherTabOptions): OtherTabs {
  const { store, signal } = options;
  let theirs: { doc: PathDocument; text: string } | null = null;

  const hide = (): void => {
    theirs = null;
    prompt.row.hidden = true;
  };

  prompt.loadNewer.addEventListener(
    'click',
    () => {
      if (!theirs) return;
      const { doc } = theirs;
      hide();
      options.loadNewer(doc);
    },
    { signal },
  );
  prompt.keepMine.addEventListener(
    'click',
    () => {
      if (!theirs) return;
      const { doc, text } = theirs;
      hide();
      const kept = fileVersion(options.getStorage, text, { points: doc.points.length });
      options.keepMine(kept.ok ? null : kept.message);
    },
    { signal },
  );
  return {
    saved(text) {
      const result = parseDocument(text);
      // Only a document can be offered; an unreadable text is still kept by the autosave before overwriting.
      if (!result.ok) return;
      if (serialize(result.doc) === serialize(store.doc)) {
        hide();
        return;
      }
      theirs = { doc: result.doc, text };
      const n = result.doc.points.length;
      prompt.text.textContent =
        `Another tab saved a different version of your path at ${when()} (${n} point${n === 1 ? '' : 's'}). ` +
        'Load it here, or keep this one? Either way the other is kept in Recent.';
      prompt.row.hidden = false;
      options.onNewer();
    },
  };
}
