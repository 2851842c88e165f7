import { addPoint, insertPoint, movePoint } from '../document';
import { panBy, toWorld, world, type ScreenPoint } from '../view';
import type { EditorContext } from './editorContext';
import { hitPath, hitPoint } from './hitTest';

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

/** The hit radius for a pointer type ("mouse", "pen", "touch"; anything else counts as a mouse), px. */
function hitRadius(pointerType: string): number {
  return Object.hasOwn(HIT_RADIUS, pointerType) ? HIT_RADIUS[pointerType as keyof typeof HIT_RADIUS] : HIT_RADIUS.mouse;
}

export interface PointerGestures {
  readonly onPointerDown: (e: PointerEvent) => void;
  readonly onPointerMove: (e: PointerEvent) => void;
  readonly onPointerUp: (e: PointerEvent) => void;
  readonly onPointerCancel: (e: PointerEvent) => void;
  /** True when no press, drag or pan is under way. */
  readonly idle: () => boolean;
}

/**
 * The pointer gestures on the canvas: a click on empty canvas adds a point at the end; a drag on a point
 * moves it; Alt-click or double-click on the curve or polygon inserts a point there; a middle-button drag
 * or a drag on empty canvas pans.
 */
export function createPointerGestures(ctx: EditorContext): PointerGestures {
  const { canvas, deps } = ctx;
  const { store, model, state } = deps;
  let gesture: Gesture = { kind: 'none' };
  let lastClick: { at: ScreenPoint; time: number } | null = null;
  let dragCount = 0;

  /** Inserts a point on the polygon or curve under `at`; false when neither is there. */
  const insertAt = (at: ScreenPoint, radius: number): boolean => {
    const doc = store.doc;
    const hit = hitPath(doc.points, doc.settings, model.samples, state.view, at, radius);
    if (!hit) return false;
    if (ctx.apply(() => insertPoint(doc, hit.index, hit.at))) ctx.select(hit.index);
    return true;
  };

  const onPointerDown = (e: PointerEvent): void => {
    if (gesture.kind !== 'none') return;
    const at = ctx.local(e);
    if (e.button === 1) {
      e.preventDefault();
      canvas.setPointerCapture(e.pointerId);
      gesture = { kind: 'pan', id: e.pointerId, last: at };
      ctx.setCursor('grabbing');
      return;
    }
    if (e.button !== 0) return;
    canvas.focus({ preventScroll: true });
    const doc = store.doc;
    const index = hitPoint(doc.points, state.view, at, hitRadius(e.pointerType));
    canvas.setPointerCapture(e.pointerId);
    if (index >= 0) {
      const p = doc.points[index]!;
      const w = toWorld(state.view, at);
      ctx.select(index);
      gesture = { kind: 'drag', id: e.pointerId, index, merge: `drag-${++dragCount}`, dx: p.x - w.x, dy: p.y - w.y };
      ctx.setCursor('grabbing');
      return;
    }
    gesture = { kind: 'press', id: e.pointerId, start: at, last: at, alt: e.altKey, moved: false };
  };

  const onPointerMove = (e: PointerEvent): void => {
    const at = ctx.local(e);
    const g = gesture;
    if (g.kind === 'none') {
      const over = hitPoint(store.doc.points, state.view, at, hitRadius(e.pointerType)) >= 0;
      ctx.setCursor(over ? 'pointer' : 'crosshair');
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
      ctx.apply(() => movePoint(doc, g.index, world(w.x + g.dx, w.y + g.dy)), { merge: g.merge });
    } else {
      if (!g.moved && Math.hypot(at.x - g.start.x, at.y - g.start.y) > CLICK_SLOP) {
        g.moved = true;
        ctx.setCursor('grabbing');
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
    ctx.setCursor('crosshair');
    if (g.kind === 'drag') {
      store.endMerge();
      lastClick = { at: ctx.local(e), time: e.timeStamp };
      return;
    }
    if (g.kind !== 'press' || g.moved || cancelled) return;
    const at = g.start;
    const radius = hitRadius(e.pointerType);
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
    if (doc.points.length > 0 && hitPath(doc.points, doc.settings, model.samples, state.view, at, radius)) {
      ctx.select(null);
      return;
    }
    const w = toWorld(state.view, at);
    if (ctx.apply(() => addPoint(doc, w))) ctx.select(store.doc.points.length - 1);
  };

  return {
    onPointerDown,
    onPointerMove,
    onPointerUp: (e) => {
      finish(e, false);
    },
    onPointerCancel: (e) => {
      finish(e, true);
    },
    idle: () => gesture.kind === 'none',
  };
}
