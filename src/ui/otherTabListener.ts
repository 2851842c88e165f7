// Listens for another tab's saves from the start, and loads the prompt's code (otherTab.ts, a chunk of its
// own) when the first one arrives. Saves that arrive while it loads are handed to it in order.
import { AUTOSAVE_KEY } from '../document/autosave';
import type { FileSection } from './fileSection';
import { loadFailure } from './onFirstUse';
import type { OtherTabOptions, OtherTabs } from './otherTab';

/**
 * Listens for the other tabs' saves (the `storage` event of the autosave key) and runs the prompt in
 * `prompt`; `say` gets the sentence when the prompt's code could not be loaded (the next save tries again).
 * Returns what handles one such save, for one made before this listener was added.
 */
export function listenForOtherTabs(
  prompt: FileSection['otherTab'],
  options: OtherTabOptions,
  say: (text: string) => void,
): (text: string) => void {
  let tabs: Promise<OtherTabs> | null = null;
  const saved = (text: string): void => {
    tabs ??= import('./otherTab').then((m) => m.createOtherTabs(prompt, options));
    tabs.then(
      (t) => {
        if (!options.signal.aborted) t.saved(text);
      },
      (error: unknown) => {
        tabs = null;
        say(loadFailure("The other tab's version", error));
      },
    );
  };
  window.addEventListener(
    'storage',
    (e) => {
      if (e.key !== AUTOSAVE_KEY || e.newValue === null) return;
      saved(e.newValue);
    },
    { signal: options.signal },
  );
  return saved;
}
