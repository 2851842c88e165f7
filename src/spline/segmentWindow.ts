import { isClosed } from './isClosed';
import type { Ends, Point, SplineKind } from './types';

/**
 * What a window point is: a control point the user placed ('point'), a phantom point the open-end rule
 * adds ('phantom'), a Bézier anchor the curve passes through ('anchor') or a Bézier handle ('handle').
 * 'derived' marks the Bézier points computed from a segment's own coefficients (see segmentForm).
 */
export const WINDOW_ROLES = ['point', 'phantom', 'anchor', 'handle', 'derived'] as const;
export type WindowRole = (typeof WINDOW_ROLES)[number];

/** One of the four points of a segment's window, world px. */
export interface WindowPoint {
  readonly x: number;
  readonly y: number;
  readonly role: WindowRole;
  /** The index of the control point it is (or, for a phantom, is built from: 2P₀ − P₁ names 0); −1 if none. */
  readonly index: number;
}

/** The options the window rule reads (a document's settings have them). */
export interface WindowOptions {
  readonly kind: SplineKind;
  readonly closed: boolean;
  readonly ends: Ends;
}

/**
 * The four points W₀ … W₃ that segment `segment` of a fixed-matrix kind is built from, the same rule as
 * createSpline: windowed kinds use Eᵢ … Eᵢ₊₃ of E = [phantom, P₀ … Pₙ₋₁, phantom] (ends 'reflect':
 * 2P₀ − P₁ and 2Pₙ₋₁ − Pₙ₋₂; 'duplicate': P₀ and Pₙ₋₁, still marked phantom; 'none': no phantoms), or
 * Pᵢ₋₁ … Pᵢ₊₂ mod n when closed; Bézier uses P₃ₖ … P₃ₖ₊₃ (mod n when closed): anchor, handle, handle,
 * anchor. Null when the segment does not exist or is not a full cubic window (a Bézier piece of one or two
 * leftover points: its form is derived from its coefficients).
 */
export function segmentWindow(points: readonly Point[], options: WindowOptions, segment: number): WindowPoint[] | null {
  const n = points.length;
  if (!Number.isInteger(segment) || segment < 0) return null;
  const closed = isClosed(n, options);
  if (options.kind === 'bezier') {
    const start = 3 * segment;
    const last = closed ? n : n - 1;
    if (start + 3 > last) return null;
    const roles: readonly WindowRole[] = ['anchor', 'handle', 'handle', 'anchor'];
    return roles.map((role, k) => at(points, (start + k) % n, role));
  }
  if (closed) {
    if (segment >= n) return null;
    return [0, 1, 2, 3].map((k) => at(points, (segment - 1 + k + n) % n, 'point'));
  }
  if (options.ends === 'none') {
    if (segment + 3 >= n) return null;
    return [0, 1, 2, 3].map((k) => at(points, segment + k, 'point'));
  }
  if (n < 2 || segment >= n - 1) return null;
  const window: WindowPoint[] = [];
  for (let k = 0; k < 4; k++) {
    const e = segment + k; // index into E; E₀ and Eₙ₊₁ are the phantoms
    if (e === 0) window.push(phantom(points, 0, 1, options.ends));
    else if (e === n + 1) window.push(phantom(points, n - 1, n - 2, options.ends));
    else window.push(at(points, e - 1, 'point'));
  }
  return window;
}

function at(points: readonly Point[], index: number, role: WindowRole): WindowPoint {
  const p = points[index]!;
  return { x: p.x, y: p.y, role, index };
}

/** The phantom beyond end point `end` (its neighbour `next`): reflected, 2P_end − P_next, or duplicated. */
function phantom(points: readonly Point[], end: number, next: number, ends: Ends): WindowPoint {
  const p = points[end]!;
  const q = points[next]!;
  return ends === 'reflect'
    ? { x: 2 * p.x - q.x, y: 2 * p.y - q.y, role: 'phantom', index: end }
    : { x: p.x, y: p.y, role: 'phantom', index: end };
}
