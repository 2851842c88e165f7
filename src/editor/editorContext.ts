import type { CommitOptions, Edit } from '../document';
import type { Point } from '../spline/types';
import { screen, type ScreenPoint } from '../view';
import type { EditorDeps } from './setupEditor';

/** What the editor's pointer and keyboard handlers share: the canvas, the deps and a few helpers. */
export interface EditorContext {
  readonly canvas: HTMLCanvasElement;
  readonly deps: EditorDeps;
  /** True while a pointer gesture focuses the canvas (so the keyboard cursor does not show). */
  focusFromPointer: boolean;
  /** Commits the edit `make` builds; when it throws, reports it through `deps.onError` and returns false. */
  apply(make: () => Edit, options?: CommitOptions): boolean;
  /**
   * Selects point `index` (or none), asking for a render and announcing the point when the selection
   * changed; the keyboard cursor, when shown, moves to the point.
   */
  select(index: number | null): void;
  /** Announces the selected point ("Point 3 of 8 at (412, 233)"), or that none is selected. */
  announceSelection(): void;
  /** Sets the canvas cursor, touching the DOM only when it changes. */
  setCursor(cursor: string): void;
  /** The event's position on the canvas, drawing px (CSS px / pixelScale) from its top-left corner. */
  local(e: MouseEvent): ScreenPoint;
}

function pointsText(n: number): string {
  return n === 1 ? '1 point' : `${n} points`;
}

/** "Point 3 of 8 at (412, 233)": point `index` (0-based) of `n`, its coordinates rounded to world px. */
export function pointAnnouncement(index: number, n: number, p: Point): string {
  return `Point ${index + 1} of ${n} at (${Math.round(p.x)}, ${Math.round(p.y)})`;
}

export function createEditorContext(canvas: HTMLCanvasElement, deps: EditorDeps): EditorContext {
  const { store, state } = deps;
  const announceSelection = (): void => {
    if (!deps.announce) return;
    const index = state.selected;
    const n = store.doc.points.length;
    const p = index === null ? undefined : store.doc.points[index];
    deps.announce(p && index !== null ? pointAnnouncement(index, n, p) : `No point selected; ${pointsText(n)}.`);
  };
  return {
    canvas,
    deps,
    focusFromPointer: false,
    apply(make, options = {}) {
      try {
        const edit = make();
        store.commit(edit.doc, { change: edit.change, ...options });
        return true;
      } catch (error) {
        deps.onError(error);
        return false;
      }
    },
    select(index) {
      if (state.selected !== index) {
        state.selected = index;
        const p = index === null ? undefined : store.doc.points[index];
        if (p && state.cursor) state.cursor = { x: p.x, y: p.y };
        announceSelection();
        deps.requestRender();
      }
    },
    announceSelection,
    setCursor(cursor) {
      if (canvas.style.cursor !== cursor) canvas.style.cursor = cursor;
    },
    local(e) {
      const r = canvas.getBoundingClientRect();
      const k = deps.pixelScale?.() ?? 1;
      return screen((e.clientX - r.left) / k, (e.clientY - r.top) / k);
    },
  };
}
