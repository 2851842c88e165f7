import type { CommitOptions, Edit } from '../document';
import { screen, type ScreenPoint } from '../view';
import type { EditorDeps } from './setupEditor';

/** What the editor's pointer and keyboard handlers share: the canvas, the deps and a few helpers. */
export interface EditorContext {
  readonly canvas: HTMLCanvasElement;
  readonly deps: EditorDeps;
  /** Commits the edit `make` builds; when it throws, reports it through `deps.onError` and returns false. */
  apply(make: () => Edit, options?: CommitOptions): boolean;
  /** Selects point `index` (or none), asking for a render when the selection changed. */
  select(index: number | null): void;
  /** Sets the canvas cursor, touching the DOM only when it changes. */
  setCursor(cursor: string): void;
  /** The event's position on the canvas, CSS px from its top-left corner. */
  local(e: MouseEvent): ScreenPoint;
}

export function createEditorContext(canvas: HTMLCanvasElement, deps: EditorDeps): EditorContext {
  const { store, state } = deps;
  return {
    canvas,
    deps,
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
        deps.requestRender();
      }
    },
    setCursor(cursor) {
      if (canvas.style.cursor !== cursor) canvas.style.cursor = cursor;
    },
    local(e) {
      const r = canvas.getBoundingClientRect();
      return screen(e.clientX - r.left, e.clientY - r.top);
    },
  };
}
