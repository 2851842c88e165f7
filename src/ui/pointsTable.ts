// The "Points" table: every control point with editable x and y fields, so coordinates can be read and typed
// exactly. Folded away by default; loaded when the section (pointsSection.ts) is first unfolded and built
// only while open, a page of rows at a time, so a 100,000-point document costs nothing until the user asks
// and never more than one page of inputs.
import { checkNumber, movePoint } from '../document';
import { COORDINATE_LIMIT } from '../document/validate';
import { el } from './controls';
import type { PointsTableDeps } from './pointsSection';

/** Rows per page of the table. */
export const POINTS_PAGE = 50;

export interface PointsTableRows {
  /** Marks the selected row and turns to its page when the selection changed; cheap when nothing did. */
  showSelection(index: number | null): void;
}

const COORDINATE = { min: -COORDINATE_LIMIT, max: COORDINATE_LIMIT, integer: false } as const;
const OWNER = 'points-table';

interface Row {
  readonly tr: HTMLTableRowElement;
  readonly head: HTMLTableCellElement;
  readonly x: HTMLInputElement;
  readonly y: HTMLInputElement;
}

/**
 * Fills the section `element` (a `<details>` whose summary pointsSection.ts keeps) with the table, its
 * empty-path hint and its pager; `selection` is the point selected so far.
 */
export function fillPointsTable(
  element: HTMLDetailsElement,
  deps: PointsTableDeps,
  selection: number | null,
): PointsTableRows {
  const { store, message, signal } = deps;
  const table = el('table', 'pl-points-table');
  table.setAttribute('aria-label', 'Points');
  const thead = el('thead');
  const headRow = el('tr');
  for (const name of ['#', 'x', 'y']) {
    const th = el('th', undefined, name);
    th.scope = 'col';
    headRow.append(th);
  }
  thead.append(headRow);
  const tbody = el('tbody');
  table.append(thead, tbody);
  const empty = el('p', 'pl-hint', 'No points yet: click the canvas, or focus it and press Enter.');
  const pager = el('div', 'pl-points-pager');
  const prev = el('button', 'pl-button', 'Previous points');
  prev.type = 'button';
  const next = el('button', 'pl-button', 'Next points');
  next.type = 'button';
  const range = el('span', 'pl-points-range');
  range.setAttribute('aria-live', 'polite');
  pager.append(prev, range, next);
  element.append(empty, table, pager);

  const rows: Row[] = [];
  let shownSelection = selection;
  let page = selection === null ? 0 : Math.floor(selection / POINTS_PAGE);

  const makeRow = (): Row => {
    const tr = el('tr');
    const head = el('th');
    head.scope = 'row';
    const cell = (): HTMLInputElement => {
      const input = el('input', 'pl-points-input');
      input.type = 'number';
      input.step = 'any';
      input.inputMode = 'decimal';
      return input;
    };
    const x = cell();
    const y = cell();
    const tx = el('td');
    tx.append(x);
    const ty = el('td');
    ty.append(y);
    tr.append(head, tx, ty);
    const row: Row = { tr, head, x, y };
    for (const [input, axis] of [
      [x, 'x'],
      [y, 'y'],
    ] as const) {
      input.addEventListener(
        'change',
        () => {
          commit(row, input, axis);
        },
        { signal },
      );
      input.addEventListener(
        'focus',
        () => {
          focusRow(row);
        },
        { signal },
      );
      input.addEventListener(
        'keydown',
        (e) => {
          if (e.key !== 'Escape') return;
          // Escape puts back the document's value; the canvas keeps its selection.
          e.stopPropagation();
          write(row, true);
          clearError(input);
        },
        { signal },
      );
      input.addEventListener(
        'blur',
        () => {
          write(row, true);
        },
        { signal },
      );
    }
    return row;
  };

  const indexOf = (row: Row): number => page * POINTS_PAGE + rows.indexOf(row);

  const clearError = (input: HTMLInputElement): void => {
    input.removeAttribute('aria-invalid');
    if (message.owner === OWNER) message.show('', 'info', '');
  };

  const focusRow = (row: Row): void => {
    const index = indexOf(row);
    if (index < store.doc.points.length && deps.selected() !== index) deps.select(index);
  };

  /** Commits the typed coordinate (Enter or leaving the field), or says why not and changes nothing. */
  const commit = (row: Row, input: HTMLInputElement, axis: 'x' | 'y'): void => {
    const index = indexOf(row);
    const doc = store.doc;
    const p = doc.points[index];
    if (!p) return;
    const label = `Point ${index + 1} ${axis}`;
    const value = input.valueAsNumber;
    const wrong = Number.isNaN(value)
      ? `${label} must be a number (got ${input.value === '' ? 'nothing' : JSON.stringify(input.value)}).`
      : checkNumber(value, { label, ...COORDINATE });
    if (wrong !== undefined) {
      input.setAttribute('aria-invalid', 'true');
      message.show(wrong, 'error', OWNER);
      write(row, true);
      return;
    }
    clearError(input);
    const target = axis === 'x' ? { x: value, y: p.y } : { x: p.x, y: value };
    try {
      const edit = movePoint(doc, index, target);
      store.commit(edit.doc, { change: edit.change });
    } catch (error) {
      message.show(error instanceof Error ? error.message : String(error), 'error', OWNER);
      write(row, true);
    }
  };

  /** Writes point values into a row; a focused field being typed in keeps its text unless `force`. */
  const write = (row: Row, force: boolean): void => {
    const index = indexOf(row);
    const p = store.doc.points[index];
    if (!p) return;
    const label = String(index + 1);
    if (row.head.textContent !== label) row.head.textContent = label;
    for (const [input, value, axis] of [
      [row.x, p.x, 'x'],
      [row.y, p.y, 'y'],
    ] as const) {
      const name = `Point ${label} ${axis}`;
      if (input.getAttribute('aria-label') !== name) input.setAttribute('aria-label', name);
      if (!force && document.activeElement === input) continue;
      const text = String(value);
      if (input.value !== text) input.value = text;
    }
  };

  const render = (): void => {
    if (!element.open) return;
    const n = store.doc.points.length;
    const pages = Math.max(1, Math.ceil(n / POINTS_PAGE));
    page = Math.min(page, pages - 1);
    const first = page * POINTS_PAGE;
    const count = Math.min(POINTS_PAGE, n - first);
    while (rows.length < count) rows.push(makeRow());
    while (tbody.children.length > count) tbody.lastElementChild?.remove();
    for (let i = 0; i < count; i++) {
      const row = rows[i]!;
      if (row.tr.parentElement !== tbody) tbody.append(row.tr);
      write(row, false);
      const selected = first + i === shownSelection;
      if (selected) row.tr.setAttribute('aria-current', 'true');
      else row.tr.removeAttribute('aria-current');
    }
    empty.hidden = n > 0;
    table.hidden = n === 0;
    pager.hidden = n <= POINTS_PAGE;
    prev.disabled = page === 0;
    next.disabled = page >= pages - 1;
    // Written only when it changes: it is a live region, and a drag commits on every move.
    const shown = n > 0 ? `Points ${first + 1}–${first + count} of ${n.toLocaleString('en-US')}` : '';
    if (range.textContent !== shown) range.textContent = shown;
  };

  prev.addEventListener(
    'click',
    () => {
      page = Math.max(0, page - 1);
      render();
    },
    { signal },
  );
  next.addEventListener(
    'click',
    () => {
      page++;
      render();
    },
    { signal },
  );
  element.addEventListener('toggle', render, { signal });
  const unsubscribe = store.subscribe(render);
  signal.addEventListener('abort', unsubscribe);
  render();

  return {
    showSelection(index) {
      if (index === shownSelection) return;
      shownSelection = index;
      if (index !== null) page = Math.floor(index / POINTS_PAGE);
      render();
    },
  };
}
