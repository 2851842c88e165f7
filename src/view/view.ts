import type { Point } from '../spline/types';

declare const worldBrand: unique symbol;
declare const screenBrand: unique symbol;

/** A point in world coordinates (the document's px). */
export type WorldPoint = Point & { readonly [worldBrand]: true };
/** A point in screen coordinates: CSS px from the canvas's top-left corner. */
export type ScreenPoint = Point & { readonly [screenBrand]: true };

/** Marks plain coordinates as world px. */
export const world = (x: number, y: number): WorldPoint => ({ x, y }) as WorldPoint;
/** Marks plain coordinates as screen (canvas CSS) px. */
export const screen = (x: number, y: number): ScreenPoint => ({ x, y }) as ScreenPoint;

/**
 * The pan/zoom transform: screen = world · scale + offset. Immutable; the functions below make new ones.
 * The identity (scale 1, offset 0) maps one world px to one CSS px at the canvas's top-left.
 */
export interface View {
  /** Zoom, screen px per world px, in [MIN_SCALE, MAX_SCALE]. */
  readonly scale: number;
  /** Screen position of the world origin, CSS px. */
  readonly offsetX: number;
  readonly offsetY: number;
}

export const MIN_SCALE = 0.02;
export const MAX_SCALE = 50;
/** Fit never zooms in beyond this, so a tiny path is not blown up. */
export const MAX_FIT_SCALE = 4;
export const IDENTITY_VIEW: View = { scale: 1, offsetX: 0, offsetY: 0 };

export function toScreen(view: View, p: Point): ScreenPoint {
  return screen(p.x * view.scale + view.offsetX, p.y * view.scale + view.offsetY);
}

export function toWorld(view: View, p: ScreenPoint): WorldPoint {
  return world((p.x - view.offsetX) / view.scale, (p.y - view.offsetY) / view.scale);
}

/** Zooms by `factor` keeping the world point under `anchor` fixed on screen; the scale is clamped. */
export function zoomAbout(view: View, anchor: ScreenPoint, factor: number): View {
  const scale = Math.min(MAX_SCALE, Math.max(MIN_SCALE, view.scale * factor));
  const w = toWorld(view, anchor);
  return { scale, offsetX: anchor.x - w.x * scale, offsetY: anchor.y - w.y * scale };
}

/** Moves the view by (dx, dy) screen px. */
export function panBy(view: View, dx: number, dy: number): View {
  return { scale: view.scale, offsetX: view.offsetX + dx, offsetY: view.offsetY + dy };
}

/**
 * The least margin fitView leaves on each side, as a fraction of the canvas's width (left and right) and
 * height (top and bottom): 5 % clear, plus room for the points' rings and the curve's stroke.
 */
export const FIT_MARGIN = 0.06;

/**
 * The exact bounding box of each segment of a curve sampled `grain` times per segment: `box(i, out)` writes
 * segment i's as [x from, x to, y from, y to] (path/segmentBox).
 */
export interface SegmentBoxes {
  readonly count: number;
  box(i: number, out: Float64Array): void;
}

const segBox = new Float64Array(4);

/**
 * The view that frames `points` (and `samples`, world px x/y interleaved: the curve, which may swing outside
 * its points) in a width × height (CSS px) canvas, leaving at least `margin` px and FIT_MARGIN of the canvas
 * on every side, at most at MAX_FIT_SCALE. Nothing to frame: the identity. With `segments`, the samples of a
 * segment whose exact box (widened by a rounding's worth) lies inside the box found so far are passed over:
 * they cannot widen it, so the view is the same, and a long path's samples (25.6 million at the schema's
 * limits) are mostly not read.
 */
export function fitView(
  points: readonly Point[],
  width: number,
  height: number,
  margin = 40,
  samples?: ArrayLike<number>,
  segments?: SegmentBoxes,
): View {
  if (points.length === 0 || width <= 0 || height <= 0) return IDENTITY_VIEW;
  let minX = Infinity,
    minY = Infinity,
    maxX = -Infinity,
    maxY = -Infinity;
  for (const p of points) {
    if (p.x < minX) minX = p.x;
    if (p.x > maxX) maxX = p.x;
    if (p.y < minY) minY = p.y;
    if (p.y > maxY) maxY = p.y;
  }
  const n = samples ? samples.length - (samples.length % 2) : 0;
  const scan = (from: number, to: number): void => {
    for (let k = from; k < to; k += 2) {
      const x = samples![k]!;
      const y = samples![k + 1]!;
      if (x < minX) minX = x;
      if (x > maxX) maxX = x;
      if (y < minY) minY = y;
      if (y > maxY) maxY = y;
    }
  };
  const count = segments?.count ?? 0;
  // Pairs per segment, when the samples are the segments' (each segment's last pair the next one's first).
  const per = count > 0 ? (n / 2 - 1) / count : 0;
  if (!(per >= 1 && Number.isInteger(per))) scan(0, n);
  else {
    for (let i = 0; i < count; i++) {
      segments!.box(i, segBox);
      const [x0, x1, y0, y1] = segBox as unknown as [number, number, number, number];
      const pad = 1e-9 * (Math.abs(x0) + Math.abs(x1) + Math.abs(y0) + Math.abs(y1) + 1);
      if (x0 - pad < minX || x1 + pad > maxX || y0 - pad < minY || y1 + pad > maxY) {
        scan(2 * i * per, 2 * (i + 1) * per + 2);
      }
    }
  }
  const w = Math.max(maxX - minX, 1e-9);
  const h = Math.max(maxY - minY, 1e-9);
  const availW = Math.max(width - 2 * Math.max(margin, FIT_MARGIN * width), 1);
  const availH = Math.max(height - 2 * Math.max(margin, FIT_MARGIN * height), 1);
  const scale = Math.min(MAX_SCALE, Math.max(MIN_SCALE, Math.min(MAX_FIT_SCALE, availW / w, availH / h)));
  const cx = (minX + maxX) / 2;
  const cy = (minY + maxY) / 2;
  return { scale, offsetX: width / 2 - cx * scale, offsetY: height / 2 - cy * scale };
}

/** Whether every point lies inside the width × height canvas under `view`, with `margin` px to spare. */
export function allVisible(view: View, points: readonly Point[], width: number, height: number, margin = 0): boolean {
  for (const p of points) {
    const s = toScreen(view, p);
    if (s.x < margin || s.y < margin || s.x > width - margin || s.y > height - margin) return false;
  }
  return true;
}
