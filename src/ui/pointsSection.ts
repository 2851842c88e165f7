// The panel's collapsed "Points" section: its summary ("Points (5)") is there from the start and follows the
// document; the table itself (pointsTable.ts) loads the first time the section is unfolded.
import type { Store } from '../document';
import { el } from './controls';
import type { MessageView } from './message';
import { onFirstUse } from './onFirstUse';
import type { PointsTableRows } from './pointsTable';

export interface PointsTableDeps {
  readonly store: Store;
  readonly message: MessageView;
  /** The selected point's index, or null. */
  selected(): number | null;
  /** Selects point `index` on the canvas (the editor's selection). */
  select(index: number): void;
  readonly signal: AbortSignal;
}

export interface PointsTable {
  readonly element: HTMLDetailsElement;
  /** Marks the selected row and turns to its page when the selection changed; cheap when nothing did. */
  showSelection(index: number | null): void;
}

export function createPointsTable(deps: PointsTableDeps): PointsTable {
  const { store, message, signal } = deps;
  const element = el('details', 'pl-points');
  const summary = el('summary', undefined, 'Points');
  element.append(summary);
  const count = (): void => {
    const n = store.doc.points.length;
    const text = n === 0 ? 'Points' : `Points (${n.toLocaleString('en-US')})`;
    if (summary.textContent !== text) summary.textContent = text;
  };
  const unsubscribe = store.subscribe(count);
  signal.addEventListener('abort', unsubscribe);
  count();

  let rows: PointsTableRows | null = null;
  let selection: number | null = null;
  const load = onFirstUse(
    () => import('./pointsTable'),
    'The Points table',
    (text) => {
      message.show(text, 'error', 'app');
    },
  );
  element.addEventListener(
    'toggle',
    () => {
      if (!element.open || rows) return;
      void load().then((m) => {
        if (!m || rows || signal.aborted) return;
        rows = m.fillPointsTable(element, deps, selection);
      });
    },
    { signal },
  );
  return {
    element,
    showSelection(index) {
      selection = index;
      rows?.showSelection(index);
    },
  };
}
