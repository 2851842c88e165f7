import { isClosed } from './isClosed';
import type { Ends, Spline, SplineKind } from './types';

/**
 * How smoothly two segments meet, from the one-sided derivatives at the joint: 'C2' (P′ and P″ agree),
 * 'C1' (P′ agrees), 'G1' (P′ has the same direction, the sine of the angle within 1e-7, not the same
 * length), 'C0' (the curve only meets), 'none' (it does not meet).
 */
export const CONTINUITIES = ['C2', 'C1', 'G1', 'C0', 'none'] as const;
export type Continuity = (typeof CONTINUITIES)[number];

/** The two segments meeting at a joint: the end (u = 1) of `before` and the start (u = 0) of `after`. */
export interface Joint {
  readonly before: number;
  readonly after: number;
}

/** Relative tolerance of the comparisons: far above rounding in the coefficients, far below a visible kink. */
const REL = 1e-9;

/**
 * The continuity at the joint where segment `joint.before` ends and `joint.after` starts, from the exact
 * one-sided derivatives: with L = P_before(1), R = P_after(0) and the same for P′ and P″, equal means
 * within 1e-9 of the largest magnitude compared (plus 1e-9 px, so a zero derivative compares sanely).
 */
export function jointContinuity(spline: Spline, joint: Joint): Continuity {
  const c = spline.coefficients;
  const l = 8 * joint.before;
  const r = 8 * joint.after;
  // At u = 1: P = a+b+c+d, P′ = 3a+2b+c, P″ = 6a+2b. At u = 0: P = d, P′ = c, P″ = 2b.
  const end = (o: number): [number, number, number] => [
    c[o]! + c[o + 1]! + c[o + 2]! + c[o + 3]!,
    3 * c[o]! + 2 * c[o + 1]! + c[o + 2]!,
    6 * c[o]! + 2 * c[o + 1]!,
  ];
  const start = (o: number): [number, number, number] => [c[o + 3]!, c[o + 2]!, 2 * c[o + 1]!];
  const [lx, l1x, l2x] = end(l);
  const [ly, l1y, l2y] = end(l + 4);
  const [rx, r1x, r2x] = start(r);
  const [ry, r1y, r2y] = start(r + 4);
  const same = (ax: number, ay: number, bx: number, by: number): boolean => {
    const scale = Math.max(Math.hypot(ax, ay), Math.hypot(bx, by));
    return Math.hypot(ax - bx, ay - by) <= REL * scale + REL;
  };
  if (!same(lx, ly, rx, ry)) return 'none';
  if (same(l1x, l1y, r1x, r1y)) return same(l2x, l2y, r2x, r2y) ? 'C2' : 'C1';
  // Same direction: |sin| of the angle between P′ₗ and P′ᵣ within 1e-7, and not opposite (dot > 0). Where
  // either derivative is zero the sine is 0/0 = NaN, which fails the comparison: a zero vector has no direction.
  const cross = (l1x * r1y - l1y * r1x) / (Math.hypot(l1x, l1y) * Math.hypot(r1x, r1y));
  const dot = l1x * r1x + l1y * r1y;
  return Math.abs(cross) <= 1e-7 && dot > 0 ? 'G1' : 'C0';
}

/** What jointAtPoint reads: the kind, the closed flag and whether an open windowed curve has phantoms. */
export interface JointOptions {
  readonly kind: SplineKind;
  readonly closed: boolean;
  readonly ends: Ends;
}

/**
 * The joint that control point `index` stands for: for windowed kinds the joint between the segments that
 * run into and out of it (segment i runs between window points W₁ and W₂); for Bézier the joint at an
 * anchor P₃ₖ, a handle standing for its anchor (P₃ₖ₊₁ for P₃ₖ, P₃ₖ₊₂ for P₃ₖ₊₃). Null at an open end, or
 * when there is no such joint.
 * @param segmentCount the spline's segment count.
 */
export function jointAtPoint(
  pointCount: number,
  segmentCount: number,
  options: JointOptions,
  index: number,
): Joint | null {
  const n = pointCount;
  const closed = isClosed(n, options);
  if (!Number.isInteger(index) || index < 0 || index >= n || segmentCount < (closed ? 1 : 2)) return null;
  let after: number;
  if (options.kind === 'bezier') {
    const anchor = 3 * Math.round(index / 3);
    after = anchor / 3;
  } else {
    // Segment i runs from point i (closed or with phantoms) or from point i + 1 (ends 'none').
    after = closed || options.ends !== 'none' ? index : index - 1;
  }
  if (closed) {
    after = ((after % segmentCount) + segmentCount) % segmentCount;
    return { before: (after - 1 + segmentCount) % segmentCount, after };
  }
  if (after <= 0 || after >= segmentCount) return null;
  return { before: after - 1, after };
}
