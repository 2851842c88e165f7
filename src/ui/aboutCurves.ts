// The panel's collapsed "About the curves" section. Its summary is there from the start; the notes (help.ts,
// shared with the help sheet) load and fill it the first time it is unfolded.
import { el } from './controls';
import { onFirstUse } from './onFirstUse';

/** A collapsed `<details>` "About the curves"; `say` shows an error (the notes failing to load). */
export function createAboutCurves(say: (text: string) => void, signal: AbortSignal): HTMLDetailsElement {
  const details = el('details', 'pl-help');
  details.append(el('summary', undefined, 'About the curves'));
  const load = onFirstUse(() => import('./help'), 'The notes on the curves', say);
  let filled = false;
  const fill = (): void => {
    if (!details.open || filled) return;
    void load().then((help) => {
      if (!help || filled) return;
      filled = true;
      details.append(...help.curveNotes());
    });
  };
  details.addEventListener('toggle', fill, { signal });
  return details;
}
