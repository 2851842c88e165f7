import { addPoint, insertPoint, movePoint } from '../document';
import { panBy, screen, toWorld, world, zoomAbout, type ScreenPoint } from '../view';
import type { EditorContext } from './editorContext';
import { hitPath, hitPoint } from './hitTest';

/** Screen px within which a pointer hits a point or the path; touch gets a larger target. */
const HIT_RADIUS = { mouse: 9, pen: 9, touch: 18 } as const;
/** A press that moves less than this (CSS px) is a click, not a drag. */
const CLICK_SLOP = 5;
/** Two clicks within this time (ms) and distance (CSS px) are a double click. */
const DOUBLE_MS = 450;
const DOUBLE_PX = 10;
/** A touch or pen press held this long (ms) without moving inserts a point on the curve under it. */
export const LONG_PRESS_MS = 550;

type Gesture =
  | { kind: 'none' }
  | { kind: 'press'; id: number; start: ScreenPoint; alt: boolean; moved: boolean; last: ScreenPoint }
  | { kind: 'drag'; id: number; index: number; merge: string; dx: number; dy: number }
  | { kind: 'pan'; id: number; last: ScreenPoint }
  | { kind: 'pinch'; a: number; b: number; mid: ScreenPoint; span: number }
  /** A gesture that is over though its pointer is still down (a long press that inserted, a pinch's last finger). */
  | { kind: 'spent'; id: number };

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
 * or a drag on empty canvas pans. Touch: two fingers pinch to zoom about their midpoint and pan as it
 * moves; a touch or pen press held still for LONG_PRESS_MS on the curve inserts a point there.
 */
export function createPointerGestures(ctx: EditorContext): PointerGestures {
  const { canvas, deps } = ctx;
  const { store, model, state } = deps;
  let gesture: Gesture = { kind: 'none' };
  let lastClick: { at: ScreenPoint; time: number } | null = null;
  let dragCount = 0;
  /** Where each finger on the canvas is (touch pointers only), drawing px. */
  const touches = new Map<number, ScreenPoint>();
  let longPress: ReturnType<typeof setTimeout> | undefined;
  const stopLongPress = (): void => {
    if (longPress !== undefined) clearTimeout(longPress);
    longPress = undefined;
  };

  /**
   * Captures pointer `id` to the canvas. A press handed over after the gestures' chunk loaded may come when
   * its pointer is already up (the release is handed over next): there is nothing to capture then.
   */
  const capture = (id: number): void => {
    try {
      canvas.setPointerCapture(id);
    } catch {
      // NotFoundError: no active pointer with this id.
    }
  };

  const midpoint = (a: ScreenPoint, b: ScreenPoint): ScreenPoint => screen((a.x + b.x) / 2, (a.y + b.y) / 2);

  /** Two fingers down: whatever the first one was doing ends (a drag keeps what it did) and a pinch starts. */
  const startPinch = (): void => {
    stopLongPress();
    if (gesture.kind === 'drag') store.endMerge();
    const [[a, pa], [b, pb]] = [...touches.entries()] as [[number, ScreenPoint], [number, ScreenPoint]];
    gesture = { kind: 'pinch', a, b, mid: midpoint(pa, pb), span: Math.max(1, Math.hypot(pb.x - pa.x, pb.y - pa.y)) };
  };

  /** Inserts a point on the polygon or curve under `at`; false when neither is there. */
  const insertAt = (at: ScreenPoint, radius: number): boolean => {
    const doc = store.doc;
    const hit = hitPath(doc.points, doc.settings, model.samples, state.view, at, radius);
    if (!hit) return false;
    if (ctx.apply(() => insertPoint(doc, hit.index, hit.at))) ctx.select(hit.index);
    return true;
  };

  const onPointerDown = (e: PointerEvent): void => {
    const at = ctx.local(e);
    if (e.pointerType === 'touch') {
      touches.set(e.pointerId, at);
      if (touches.size === 2 && gesture.kind !== 'pinch' && gesture.kind !== 'pan') {
        capture(e.pointerId);
        startPinch();
        return;
      }
    }
    if (gesture.kind !== 'none') return;
    if (e.button === 1) {
      e.preventDefault();
      capture(e.pointerId);
      gesture = { kind: 'pan', id: e.pointerId, last: at };
      ctx.setCursor('grabbing');
      return;
    }
    if (e.button !== 0) return;
    // A pointer's focus is not a keyboard user's: the keyboard cursor stays hidden.
    ctx.focusFromPointer = true;
    canvas.focus({ preventScroll: true });
    ctx.focusFromPointer = false;
    const doc = store.doc;
    const index = hitPoint(doc.points, state.view, at, hitRadius(e.pointerType));
    capture(e.pointerId);
    if (index >= 0) {
      const p = doc.points[index]!;
      const w = toWorld(state.view, at);
      ctx.select(index);
      gesture = { kind: 'drag', id: e.pointerId, index, merge: `drag-${++dragCount}`, dx: p.x - w.x, dy: p.y - w.y };
      ctx.setCursor('grabbing');
      deps.onGrab?.(index);
      return;
    }
    gesture = { kind: 'press', id: e.pointerId, start: at, last: at, alt: e.altKey, moved: false };
    if (e.pointerType === 'touch' || e.pointerType === 'pen') {
      const id = e.pointerId;
      const radius = hitRadius(e.pointerType);
      stopLongPress();
      longPress = setTimeout(() => {
        longPress = undefined;
        const g = gesture;
        if (g.kind !== 'press' || g.id !== id || g.moved) return;
        if (insertAt(g.start, radius)) gesture = { kind: 'spent', id };
      }, LONG_PRESS_MS);
    }
  };

  const onPointerMove = (e: PointerEvent): void => {
    const at = ctx.local(e);
    if (e.pointerType === 'touch' && touches.has(e.pointerId)) touches.set(e.pointerId, at);
    const g = gesture;
    if (g.kind === 'pinch') {
      if (e.pointerId !== g.a && e.pointerId !== g.b) return;
      const pa = touches.get(g.a);
      const pb = touches.get(g.b);
      if (!pa || !pb) return;
      const mid = midpoint(pa, pb);
      const span = Math.max(1, Math.hypot(pb.x - pa.x, pb.y - pa.y));
      // Pan with the midpoint, then zoom about it by the change in the fingers' spread.
      state.view = zoomAbout(panBy(state.view, mid.x - g.mid.x, mid.y - g.mid.y), mid, span / g.span);
      g.mid = mid;
      g.span = span;
      deps.requestRender();
      return;
    }
    if (g.kind === 'spent') return;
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
        stopLongPress();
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
    touches.delete(e.pointerId);
    const g = gesture;
    if (g.kind === 'pinch') {
      if (e.pointerId !== g.a && e.pointerId !== g.b) return;
      if (canvas.hasPointerCapture(e.pointerId)) canvas.releasePointerCapture(e.pointerId);
      // The other finger stays down but starts nothing until it lifts.
      const other = e.pointerId === g.a ? g.b : g.a;
      gesture = touches.has(other) ? { kind: 'spent', id: other } : { kind: 'none' };
      return;
    }
    if (g.kind === 'none' || e.pointerId !== g.id) return;
    stopLongPress();
    gesture = { kind: 'none' };
    if (canvas.hasPointerCapture(e.pointerId)) canvas.releasePointerCapture(e.pointerId);
    ctx.setCursor('crosshair');
    if (g.kind === 'drag') {
      store.endMerge();
      lastClick = { at: ctx.local(e), time: e.timeStamp };
      return;
    }
    if (g.kind !== 'press' || g.moved || cancelled) return;
    // (A spent gesture — a long press that inserted, a pinch's last finger — ends here with nothing to do.)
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
