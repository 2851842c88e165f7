// The panel's live readouts: <output> elements with labels, written only when their text changes
// (setReadouts runs every frame).
import { el, group, uid } from './controls';
import { formatCount, formatHeading, formatLength, formatMs, formatPathLength, formatSpeed } from './formatReadout';
import type { Readouts } from './panelTypes';

type Key = Exclude<keyof Readouts, 'mirrored'>;

const ROWS: readonly (readonly [Key, string, (v: number) => string])[] = [
  ['pathLength', 'Path length', formatPathLength],
  ['samples', 'Samples', formatCount],
  ['interpolationMs', 'Interpolation time', formatMs],
  ['parameterisationMs', 'Parameterisation time', formatMs],
  ['distance', 'Distance', formatLength],
  ['speed', 'Speed', formatSpeed],
  ['heading', 'Heading', (v) => formatHeading(v, false)],
];

export interface ReadoutView {
  /** The fieldset holding the readouts. */
  element: HTMLFieldSetElement;
  update(values: Partial<Readouts>): void;
}

/** Builds the readouts, showing zeros until the app reports. */
export function createReadouts(): ReadoutView {
  const element = group('Readouts', 'pl-readouts');
  const grid = el('div', 'pl-readout-grid');
  element.append(grid);
  const outputs = new Map<Key, HTMLOutputElement>();
  const texts = new Map<Key, string>();
  /** The value each readout last showed: an unchanged number is not formatted again. */
  const values = new Map<Key, number>();
  for (const [key, label, format] of ROWS) {
    const out = el('output', 'pl-readout');
    out.id = uid(key);
    // An <output> is a live region; these change every frame, so they must not chatter to screen readers.
    out.setAttribute('aria-live', 'off');
    const lab = el('label', 'pl-readout-label', label);
    lab.htmlFor = out.id;
    const text = format(0);
    out.textContent = text;
    texts.set(key, text);
    outputs.set(key, out);
    grid.append(lab, out);
  }
  let heading = 0;
  let mirrored = false;

  const write = (key: Key, text: string): void => {
    if (texts.get(key) === text) return;
    texts.set(key, text);
    const out = outputs.get(key);
    if (out) out.textContent = text;
  };

  return {
    element,
    update(next) {
      // An indexed loop: destructuring each row would make an iterator every frame.
      for (let r = 0; r < ROWS.length; r++) {
        const row = ROWS[r]!;
        const key = row[0];
        const format = row[2];
        if (key === 'heading') continue;
        const v = next[key];
        if (v === undefined || v === values.get(key)) continue;
        values.set(key, v);
        write(key, format(v));
      }
      if (
        (next.heading !== undefined && next.heading !== heading) ||
        (next.mirrored !== undefined && next.mirrored !== mirrored)
      ) {
        heading = next.heading ?? heading;
        mirrored = next.mirrored ?? mirrored;
        write('heading', formatHeading(heading, mirrored));
      }
    },
  };
}
