import type { Store } from '../document';
import { segmentBox } from '../path/segmentBox';
import { fitView, zoomAbout } from '../view';
import { createEditorContext } from './editorContext';
import type { EditorState } from './editorState';
import { createLazyEditorKeys } from './lazyEditorKeys';
import { createLazyPointerGestures } from './lazyPointerGestures';

/**
 * What the editor reads of the derived path: the curve's polyline for hit testing. The guarded commit
 * keeps it current for `store.doc`, so the editor only reads it.
 */
export interface EditorModel {
  /** The curve's polyline, world px, x/y interleaved. */
  readonly samples: Float64Array;
  /** Its power-basis coefficients, 8 per segment (exact segment boxes, for Fit). */
  readonly spline: { readonly coefficients: Float64Array };
}

export interface EditorDeps {
  /** The (guarded) document store: every edit goes through its commit. */
  readonly store: Store;
  /** The geometry of the current document, for hit testing on the curve. */
  readonly model: EditorModel;
  /** The view and the selection; the editor changes them and calls requestRender. */
  readonly state: EditorState;
  /** The window that receives the keyboard shortcuts. */
  readonly keyTarget: Window;
  /** Canvas size in the drawing's px (CSS px divided by pixelScale). */
  size(): { width: number; height: number };
  /** CSS px per drawing px: 1, or more when the canvas draws enlarged (lecture mode). Default 1. */
  pixelScale?(): number;
  /** Something the user sees changed (view, selection, hover). */
  requestRender(): void;
  /** An edit failed: tell the user (the document stays as it was). */
  onError(error: unknown): void;
  /** Says `text` to a screen reader (a polite live region): the selected point, the keyboard cursor. */
  announce?(text: string): void;
  /** Space on the focused canvas: play or pause. */
  togglePlay?(): void;
  /** `?`: open the help. */
  showHelp?(): void;
  /** A press on control point `index` that may drag it: before its first move. */
  onGrab?(index: number): void;
}

export interface Editor {
  /** Frames the whole path in the canvas. */
  fit(): void;
  /**
   * Loads the pointer gestures' and the keyboard shortcuts' chunks now rather than on the first pointer or
   * key; false if either failed.
   */
  loadInput(): Promise<boolean>;
  /** Removes every listener the editor added. */
  destroy(): void;
}

/**
 * Turns Pointer Events, wheel and keys on the canvas into document edits and view changes: the pointer
 * gestures (pointerGestures.ts) add, move and insert points and pan; the keys (editorKeys.ts) delete,
 * nudge, undo and redo, play and open the help; the wheel zooms about the pointer; the context menu is suppressed so a right
 * click does nothing.
 */
export function setupEditor(canvas: HTMLCanvasElement, deps: EditorDeps): Editor {
  const { store, state } = deps;
  const ctx = createEditorContext(canvas, deps);
  // One signal removes every listener below.
  const listening = new AbortController();
  const signal = listening.signal;
  // The pointer gestures load when a pointer first comes over the canvas (lazyPointerGestures.ts), the keys
  // when the canvas first gets the focus or a key is pressed (lazyEditorKeys.ts); both at the first idle
  // moment after the page has loaded at the latest (loadInput, called by main.ts).
  const pointer = createLazyPointerGestures(ctx, signal);
  const keys = createLazyEditorKeys(ctx, signal);

  const onWheel = (e: WheelEvent): void => {
    e.preventDefault();
    // deltaMode 0: pixels, 1: lines, 2: pages.
    const perUnit = e.deltaMode === 1 ? 0.05 : e.deltaMode === 2 ? 1 : 0.0015;
    const factor = Math.exp(-e.deltaY * perUnit);
    state.view = zoomAbout(state.view, ctx.local(e), factor);
    deps.requestRender();
  };
  const onContextMenu = (e: MouseEvent): void => {
    e.preventDefault();
  };

  canvas.addEventListener('pointerover', pointer.onPointerOver, { signal });
  canvas.addEventListener('pointerdown', pointer.onPointerDown, { signal });
  canvas.addEventListener('pointermove', pointer.onPointerMove, { signal });
  canvas.addEventListener('pointerup', pointer.onPointerUp, { signal });
  canvas.addEventListener('pointercancel', pointer.onPointerCancel, { signal });
  canvas.addEventListener('wheel', onWheel, { passive: false, signal });
  canvas.addEventListener('contextmenu', onContextMenu, { signal });
  deps.keyTarget.addEventListener('keydown', keys.onKeyDown, { signal });
  deps.keyTarget.addEventListener('keyup', keys.onKeyUp, { signal });
  deps.keyTarget.addEventListener('blur', keys.onBlur, { signal });
  canvas.addEventListener('focus', keys.onCanvasFocus, { signal });
  canvas.addEventListener('blur', keys.onCanvasBlur, { signal });
  ctx.setCursor('crosshair');

  return {
    fit() {
      const { width, height } = deps.size();
      const c = deps.model.spline.coefficients;
      state.view = fitView(store.doc.points, width, height, undefined, deps.model.samples, {
        count: c.length >> 3,
        box: (i, out) => {
          segmentBox(c, i, out);
        },
      });
      deps.requestRender();
    },
    loadInput: async () => {
      const [p, k] = await Promise.all([pointer.load(), keys.load()]);
      return p && k;
    },
    destroy() {
      listening.abort();
    },
  };
}
