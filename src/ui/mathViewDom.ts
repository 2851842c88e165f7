// The math view's elements: the region "Math" with its tables, outputs, the u slider, the "Basis functions"
// plot and its legend, and the "Curvature comb" checkbox. Each writer touches the DOM only on change.
import './mathView.css';
import { checkboxControl, el, uid } from './controls';
import { subscript } from './mathFormat';

import { WINDOW_COLOURS } from '../render/windowSlots';

/** A cell or output with its shown text and its exact value (data-value, for tests and copy-paste). */
export interface Cell {
  readonly node: HTMLElement;
  text: string;
  value: string;
}

function cell(node: HTMLElement): Cell {
  return { node, text: node.textContent, value: '' };
}

/** Writes the text and the exact value of a cell, each only when it changed. */
export function writeCell(c: Cell, text: string, value: string): void {
  if (c.text !== text) {
    c.text = text;
    c.node.textContent = text;
  }
  if (c.value !== value) {
    c.value = value;
    c.node.dataset.value = value;
  }
}

/** Writes an element's text only when it changed. */
export function writeText(node: HTMLElement, text: string): void {
  if (node.textContent !== text) node.textContent = text;
}

export interface MathDom {
  readonly region: HTMLElement;
  /** M: 16 cells, row-major; its note (the factor, or why the segment has a form of its own). */
  readonly matrix: readonly Cell[];
  readonly matrixNote: HTMLParagraphElement;
  /** B: per row its header (what the point is) and the x and y cells. */
  readonly windowRows: readonly { readonly head: HTMLElement; readonly x: Cell; readonly y: Cell }[];
  /** M·B = [a; b; c; d]: 8 cells, x and y per row. */
  readonly coefficients: readonly Cell[];
  readonly segment: Cell;
  readonly u: Cell;
  readonly weights: Cell;
  readonly point: Cell;
  readonly joint: Cell;
  readonly slider: HTMLInputElement;
  readonly plot: HTMLCanvasElement;
  readonly legend: HTMLParagraphElement;
  readonly comb: HTMLInputElement;
}

const U_POWERS = ['u³', 'u²', 'u', '1'] as const;
const COEFFICIENT_ROWS = ['a (u³)', 'b (u²)', 'c (u)', 'd (1)'] as const;

/**
 * A table with a caption (its accessible name) and a header row whose first cell names the row headers;
 * returns the table and its body.
 */
function table(
  caption: string,
  columns: readonly string[],
): { table: HTMLTableElement; body: HTMLTableSectionElement } {
  const t = el('table', 'pl-math-table');
  t.append(el('caption', undefined, caption));
  const head = el('thead');
  const row = el('tr');
  for (const c of columns) {
    const th = el('th', undefined, c);
    th.scope = 'col';
    row.append(th);
  }
  head.append(row);
  const body = el('tbody');
  t.append(head, body);
  return { table: t, body };
}

/** An <output> with a visible label before it, in the readout grid. */
function output(grid: HTMLElement, label: string): Cell {
  const out = el('output', 'pl-readout');
  out.id = uid('math');
  // These change every frame while playing: no chatter to screen readers.
  out.setAttribute('aria-live', 'off');
  const lab = el('label', 'pl-readout-label', label);
  lab.htmlFor = out.id;
  out.textContent = '—';
  grid.append(lab, out);
  return cell(out);
}

/** Builds the region "Math" (hidden until opened). */
export function createMathDom(): MathDom {
  const region = el('section', 'pl-math');
  const title = el('h2', undefined, 'Math');
  title.id = uid('math-title');
  region.setAttribute('aria-labelledby', title.id);
  region.hidden = true;
  const formula = el('p', 'pl-math-formula', 'P(u) = U · M · B, with U = [u³ u² u 1]');

  const m = table('Basis matrix M', ['Power', ...[0, 1, 2, 3].map((i) => `W${subscript(i)}`)]);
  const matrix: Cell[] = [];
  for (let r = 0; r < 4; r++) {
    const tr = el('tr');
    const th = el('th', undefined, U_POWERS[r]);
    th.scope = 'row';
    tr.append(th);
    for (let c = 0; c < 4; c++) {
      const td = el('td');
      tr.append(td);
      matrix.push(cell(td));
    }
    m.body.append(tr);
  }
  const matrixNote = el('p', 'pl-hint pl-math-note');
  matrixNote.id = uid('math-note');
  m.table.setAttribute('aria-describedby', matrixNote.id);

  const b = table('Control points B', ['Point', 'x', 'y']);
  const windowRows = [0, 1, 2, 3].map((slot) => {
    const tr = el('tr');
    const head = el('th', undefined, `W${subscript(slot)}`);
    head.scope = 'row';
    head.style.setProperty('--pl-slot', WINDOW_COLOURS[slot]!);
    const x = el('td');
    const y = el('td');
    tr.append(head, x, y);
    b.body.append(tr);
    return { head, x: cell(x), y: cell(y) };
  });

  const k = table('Coefficients M·B', ['Term', 'x', 'y']);
  const coefficients: Cell[] = [];
  for (const name of COEFFICIENT_ROWS) {
    const tr = el('tr');
    const th = el('th', undefined, name);
    th.scope = 'row';
    const x = el('td');
    const y = el('td');
    tr.append(th, x, y);
    k.body.append(tr);
    coefficients.push(cell(x), cell(y));
  }

  const grid = el('div', 'pl-readout-grid pl-math-outputs');
  const segment = output(grid, 'Segment');
  const u = output(grid, 'u');
  const weights = output(grid, 'Blending weights');
  const point = output(grid, 'P(u)');
  const joint = output(grid, 'Joint continuity');

  const slider = el('input', 'pl-slider pl-math-slider');
  slider.type = 'range';
  slider.min = '0';
  slider.max = '1';
  slider.step = '0.001';
  slider.value = '0';
  slider.setAttribute('aria-label', 'Scrub u');
  const sliderHint = el(
    'p',
    'pl-hint',
    'While paused, hover along the curve, or move this slider (arrow keys too) to scrub u.',
  );
  sliderHint.id = uid('hint');
  slider.setAttribute('aria-describedby', sliderHint.id);

  const figure = el('div', 'pl-math-plot');
  const plot = el('canvas');
  plot.setAttribute('role', 'img');
  plot.setAttribute('aria-label', 'Basis functions');
  const legend = el('p', 'pl-math-legend');
  legend.id = uid('math-legend');
  plot.setAttribute('aria-describedby', legend.id);
  figure.append(plot, legend);

  const comb = checkboxControl('Curvature comb');
  const combHint = el('p', 'pl-hint', 'Normals scaled by the curvature κ: a step in the comb is a C¹ joint, not C².');
  combHint.id = uid('hint');
  comb.input.setAttribute('aria-describedby', combHint.id);

  region.append(
    title,
    formula,
    m.table,
    matrixNote,
    b.table,
    k.table,
    grid,
    slider,
    sliderHint,
    figure,
    comb.row,
    combHint,
  );
  return {
    region,
    matrix,
    matrixNote,
    windowRows,
    coefficients,
    segment,
    u,
    weights,
    point,
    joint,
    slider,
    plot,
    legend,
    comb: comb.input,
  };
}
