import { addPoint, deletePoint, insertPoint, movePoint, type CommitOptions, type Edit, type Store } from '../document';
import type { EditorState } from './editorState';
import { hitPath, hitPoint } from './hitTest';
import { isTypingTarget } from './isTypingTarget';
import type { PathModel } from '../path';
import { fitView, panBy, screen, toWorld, world, zoomAbout, type ScreenPoint } from '../view';

export interface EditorDeps {
  /** The (guarded) document store: every edit goes through its commit. */
  readonly store: Store;
  /** The geometry of the current document, for hit testing on the curve. */
  readonly model: PathModel;
  /** The view and the selection; the editor changes them and calls requestRender. */
  readonly state: EditorState;
  /** The window that receives the keyboard shortcuts. */
  readonly keyTarget: Window;
  /** Canvas size, CSS px. */
  size(): { width: number; height: number };
  /** Something the user sees changed (view, selection, hover). */
  requestRender(): void;
  /** An edit failed: tell the user (the document stays as it was). */
  onError(error: unknown): void;
}

export interface Editor {
  /** Frames the whole path in the canvas. */
  fit(): void;
  /** Removes the listeners. */
  destroy(): void;
}

/** Screen px within which a pointer hits a point or the path; touch gets a larger target. */
const HIT_RADIUS = { mouse: 9, pen: 9, touch: 18 } as const;
/** A press that moves less than this (CSS px) is a click, not a drag. */
const CLICK_SLOP = 5;
/** Two clicks within this time (ms) and distance (CSS px) are a double click. */
const DOUBLE_MS = 450;
const DOUBLE_PX = 10;

type Gesture =
  | { kind: 'none' }
  | { kind: 'press'; id: number; start: ScreenPoint; alt: boolean; moved: boolean; last: ScreenPoint }
  | { kind: 'drag'; id: number; index: number; merge: string; dx: number; dy: number }
  | { kind: 'pan'; id: number; last: ScreenPoint };

/**
 * Turns Pointer Events, wheel and keys on the canvas into document edits and view changes: click on empty
 * canvas adds a point at the end; drag moves a point; Alt-click or double-click on the curve or polygon
 * inserts one there; Delete/Backspace deletes the selected point; Ctrl/Cmd+Z undoes, Ctrl/Cmd+Shift+Z and
 * Ctrl+Y redo; arrow keys nudge the selected point by 1 world px (Shift: 10); the wheel zooms about the
 * pointer; space-drag, middle-drag or a drag on empty canvas pans.
 */
export function setupEditor(canvas: HTMLCanvasElement, deps: EditorDeps): Editor {
  const { store, model, state } = deps;
  let gesture: Gesture = { kind: 'none' };
  let spaceHeld = false;
  let lastClick: { at: ScreenPoint; time: number } | null = null;
  let dragCount = 0;
  let nudgeCount = 0;
  let nudging: string | null = null;

  const apply = (make: () => Edit, options: CommitOptions = {}): boolean => {
    try {
      const edit = make();
      store.commit(edit.doc, { change: edit.change, ...options });
      return true;
    } catch (error) {
      deps.onError(error);
      return false;
    }
  };

  const local = (e: PointerEvent | WheelEvent): ScreenPoint => {
    const r = canvas.getBoundingClientRect();
    return screen(e.clientX - r.left, e.clientY - r.top);
  };

  const select = (index: number | null): void => {
    if (state.selected !== index) {
      state.selected = index;
      deps.requestRender();
    }
  };

  const setCursor = (c: string): void => {
    if (canvas.style.cursor !== c) canvas.style.cursor = c;
  };

  /** Inserts a point on the polygon or curve under `at`; false when neither is there. */
  const insertAt = (at: ScreenPoint, radius: number): boolean => {
    const doc = store.doc;
    model.update(doc);
    const hit = hitPath(doc.points, doc.settings, model.samples, state.view, at, radius);
    if (!hit) return false;
    if (apply(() => insertPoint(doc, hit.index, hit.at))) select(hit.index);
    return true;
  };

  const onPointerDown = (e: PointerEvent): void => {
    if (gesture.kind !== 'none') return;
    const at = local(e);
    if (e.button === 1 || (e.button === 0 && spaceHeld)) {
      e.preventDefault();
      canvas.setPointerCapture(e.pointerId);
      gesture = { kind: 'pan', id: e.pointerId, last: at };
      setCursor('grabbing');
      return;
    }
    if (e.button !== 0) return;
    canvas.focus({ preventScroll: true });
    const radius = HIT_RADIUS[e.pointerType as keyof typeof HIT_RADIUS] ?? HIT_RADIUS.mouse;
    const doc = store.doc;
    const index = hitPoint(doc.points, state.view, at, radius);
    canvas.setPointerCapture(e.pointerId);
    if (index >= 0) {
      const p = doc.points[index]!;
      const w = toWorld(state.view, at);
      select(index);
      gesture = { kind: 'drag', id: e.pointerId, index, merge: `drag-${++dragCount}`, dx: p.x - w.x, dy: p.y - w.y };
      setCursor('grabbing');
      return;
    }
    gesture = { kind: 'press', id: e.pointerId, start: at, last: at, alt: e.altKey, moved: false };
  };

  const onPointerMove = (e: PointerEvent): void => {
    const at = local(e);
    const g = gesture;
    if (g.kind === 'none') {
      const radius = HIT_RADIUS[e.pointerType as keyof typeof HIT_RADIUS] ?? HIT_RADIUS.mouse;
      setCursor(spaceHeld ? 'grab' : hitPoint(store.doc.points, state.view, at, radius) >= 0 ? 'pointer' : 'crosshair');
      return;
    }
    if (e.pointerId !== g.id) return;
    if (g.kind === 'pan') {
      state.view = panBy(state.view, at.x - g.last.x, at.y - g.last.y);
      g.last = at;
      deps.requestRender();
    } else if (g.kind === 'drag') {
      const w = toWorld(state.view, at);
      const doc = store.doc;
      if (g.index >= doc.points.length) return;
      apply(() => movePoint(doc, g.index, world(w.x + g.dx, w.y + g.dy)), { merge: g.merge });
    } else if (g.kind === 'press') {
      if (!g.moved && Math.hypot(at.x - g.start.x, at.y - g.start.y) > CLICK_SLOP) {
        g.moved = true;
        setCursor('grabbing');
      }
      if (g.moved) {
        // A drag that started on empty canvas pans the view.
        state.view = panBy(state.view, at.x - g.last.x, at.y - g.last.y);
        deps.requestRender();
      }
      g.last = at;
    }
  };

  const finish = (e: PointerEvent, cancelled: boolean): void => {
    const g = gesture;
    if (g.kind === 'none' || e.pointerId !== g.id) return;
    gesture = { kind: 'none' };
    if (canvas.hasPointerCapture(e.pointerId)) canvas.releasePointerCapture(e.pointerId);
    setCursor(spaceHeld ? 'grab' : 'crosshair');
    if (g.kind === 'drag') {
      store.endMerge();
      lastClick = { at: local(e), time: e.timeStamp };
      return;
    }
    if (g.kind !== 'press' || g.moved || cancelled) return;
    const at = g.start;
    const radius = HIT_RADIUS[e.pointerType as keyof typeof HIT_RADIUS] ?? HIT_RADIUS.mouse;
    const double =
      lastClick !== null &&
      e.timeStamp - lastClick.time < DOUBLE_MS &&
      Math.hypot(at.x - lastClick.at.x, at.y - lastClick.at.y) < DOUBLE_PX;
    lastClick = double ? null : { at, time: e.timeStamp };
    if (g.alt || double) {
      insertAt(at, radius);
      return;
    }
    // A single click on the curve or polygon does not add a point: it may be the start of a double click.
    const doc = store.doc;
    model.update(doc);
    if (doc.points.length > 0 && hitPath(doc.points, doc.settings, model.samples, state.view, at, radius)) {
      select(null);
      return;
    }
    const w = toWorld(state.view, at);
    if (apply(() => addPoint(doc, w))) select(store.doc.points.length - 1);
  };

  const onPointerUp = (e: PointerEvent): void => {
    finish(e, false);
  };
  const onPointerCancel = (e: PointerEvent): void => {
    finish(e, true);
  };

  const onWheel = (e: WheelEvent): void => {
    e.preventDefault();
    const perUnit = e.deltaMode === 1 ? 0.05 : e.deltaMode === 2 ? 1 : 0.0015;
    const factor = Math.exp(-e.deltaY * perUnit);
    state.view = zoomAbout(state.view, local(e), factor);
    deps.requestRender();
  };

  const nudge = (dx: number, dy: number): void => {
    const index = state.selected;
    const doc = store.doc;
    if (index === null || index >= doc.points.length) return;
    const p = doc.points[index]!;
    if (nudging === null) nudging = `nudge-${++nudgeCount}`;
    apply(() => movePoint(doc, index, world(p.x + dx, p.y + dy)), { merge: nudging });
  };

  const onKeyDown = (e: KeyboardEvent): void => {
    const mod = e.ctrlKey || e.metaKey;
    if (mod && !e.altKey) {
      const key = e.key.toLowerCase();
      if (key === 'z' || key === 'y') {
        // Text fields keep their own undo.
        if (isTypingTarget(e.target, true)) return;
        e.preventDefault();
        if (key === 'y' || e.shiftKey) store.redo();
        else store.undo();
      }
      return;
    }
    if (isTypingTarget(e.target)) return;
    switch (e.key) {
      case ' ':
        e.preventDefault();
        if (!spaceHeld) {
          spaceHeld = true;
          if (gesture.kind === 'none') setCursor('grab');
        }
        return;
      case 'Delete':
      case 'Backspace': {
        const index = state.selected;
        if (index === null || index >= store.doc.points.length) return;
        e.preventDefault();
        const doc = store.doc;
        if (apply(() => deletePoint(doc, index))) select(null);
        return;
      }
      case 'Escape':
        select(null);
        return;
      case 'ArrowLeft':
      case 'ArrowRight':
      case 'ArrowUp':
      case 'ArrowDown': {
        if (state.selected === null) return;
        e.preventDefault();
        const step = e.shiftKey ? 10 : 1;
        const dx = e.key === 'ArrowLeft' ? -step : e.key === 'ArrowRight' ? step : 0;
        const dy = e.key === 'ArrowUp' ? -step : e.key === 'ArrowDown' ? step : 0;
        nudge(dx, dy);
        return;
      }
    }
  };

  const onKeyUp = (e: KeyboardEvent): void => {
    if (e.key === ' ') {
      spaceHeld = false;
      if (gesture.kind === 'none') setCursor('crosshair');
    }
    if (e.key.startsWith('Arrow') && nudging !== null) {
      nudging = null;
      store.endMerge();
    }
  };

  const onBlur = (): void => {
    spaceHeld = false;
  };

  canvas.addEventListener('pointerdown', onPointerDown);
  canvas.addEventListener('pointermove', onPointerMove);
  canvas.addEventListener('pointerup', onPointerUp);
  canvas.addEventListener('pointercancel', onPointerCancel);
  canvas.addEventListener('wheel', onWheel, { passive: false });
  canvas.addEventListener('contextmenu', (e) => {
    e.preventDefault();
  });
  deps.keyTarget.addEventListener('keydown', onKeyDown);
  deps.keyTarget.addEventListener('keyup', onKeyUp);
  deps.keyTarget.addEventListener('blur', onBlur);
  setCursor('crosshair');

  return {
    fit() {
      const { width, height } = deps.size();
      state.view = fitView(store.doc.points, width, height);
      deps.requestRender();
    },
    destroy() {
      canvas.removeEventListener('pointerdown', onPointerDown);
      canvas.removeEventListener('pointermove', onPointerMove);
      canvas.removeEventListener('pointerup', onPointerUp);
      canvas.removeEventListener('pointercancel', onPointerCancel);
      canvas.removeEventListener('wheel', onWheel);
      deps.keyTarget.removeEventListener('keydown', onKeyDown);
      deps.keyTarget.removeEventListener('keyup', onKeyUp);
      deps.keyTarget.removeEventListener('blur', onBlur);
    },
  };
}
