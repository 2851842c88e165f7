// The heading convention: which way the Heading readout measures angles, chosen beside the readouts and
// stated under them (the statement also describes the Heading output to screen readers).
import { HEADING_CONVENTIONS, setSettings, type HeadingConvention, type Store } from '../document';
import { hint, selectControl } from './controls';

export const HEADING_CONVENTION_LABELS: Readonly<Record<HeadingConvention, string>> = {
  math: 'Math',
  screen: 'Screen',
};

/** What the Heading readout says about its numbers, per convention. */
export const HEADING_STATEMENTS: Readonly<Record<HeadingConvention, string>> = {
  math: 'Heading: degrees counter-clockwise from +x, y up (the math convention).',
  screen: 'Heading: degrees clockwise from +x, y down (the screen convention).',
};

/**
 * Adds the "Heading convention" select and the statement of the convention to the readouts fieldset,
 * tied to the Heading output by aria-describedby; commits a change through the store (one undo step).
 * @param heading the Heading readout's <output>.
 */
export function setupHeadingConvention(readouts: HTMLElement, heading: HTMLElement, store: Store): { destroy(): void } {
  const select = selectControl('Heading convention', HEADING_CONVENTIONS, HEADING_CONVENTION_LABELS);
  const statement = hint(heading, '');
  select.select.setAttribute('aria-describedby', statement.id);
  readouts.append(select.row, statement);
  const show = (): void => {
    const convention = store.doc.settings.headingConvention;
    if (select.select.value !== convention) select.select.value = convention;
    const text = HEADING_STATEMENTS[convention];
    if (statement.textContent !== text) statement.textContent = text;
  };
  const onChange = (): void => {
    const edit = setSettings(store.doc, { headingConvention: select.value() });
    if (edit.doc !== store.doc) store.commit(edit.doc, { change: edit.change });
    show();
  };
  select.select.addEventListener('change', onChange);
  const unsubscribe = store.subscribe(show);
  show();
  return {
    destroy() {
      select.select.removeEventListener('change', onChange);
      unsubscribe();
    },
  };
}
