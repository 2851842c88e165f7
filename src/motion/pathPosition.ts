import { newArcPoint, type ArcLength, type Spline } from '../spline';

/** Where the sprite is for a fraction of the way along the path. Reused when passed as `out`. */
export interface PathPosition {
  /** Position, world px. */
  x: number;
  y: number;
  /**
   * Tangent in the direction of increasing distance, px per unit fraction of the motion (so its length
   * is the speed per unit fraction, px); exactly (0, 0) where the curve stops (a cusp, duplicate points).
   */
  tx: number;
  ty: number;
  /** Arc distance from the start, px ∈ [0, length]. */
  distance: number;
}

export function createPathPosition(): PathPosition {
  return { x: 0, y: 0, tx: 0, ty: 0, distance: 0 };
}

const scratch = newArcPoint();

/** Where on the spline a position lies: segment index and parameter u ∈ [0, 1] within it. */
export interface SplineParameter {
  segment: number;
  u: number;
}

/**
 * The point at `fraction` ∈ [0, 1] (clamped) of the motion along the path. With `arcLength` the fraction
 * is of the arc length (equal fractions, equal distances: the exact-speed mode); without, it is of the
 * spline parameter (segment + u), so equal fractions cover unequal distances — the "before" picture.
 */
export function pathPosition(
  arc: ArcLength,
  spline: Spline,
  arcLength: boolean,
  fraction: number,
  out: PathPosition = createPathPosition(),
  where?: SplineParameter,
): PathPosition {
  const n = spline.segmentCount;
  const f = Math.min(Math.max(Number.isFinite(fraction) ? fraction : 0, 0), 1);
  if (n === 0) {
    out.x = out.y = out.tx = out.ty = out.distance = 0;
    if (where) where.segment = where.u = 0;
    return out;
  }
  if (arcLength) {
    const L = arc.length;
    const p = arc.at(f * L, scratch);
    out.x = p.x;
    out.y = p.y;
    // d(position)/d(fraction) = L along the unit tangent; the table's exact tangent is (0, 0) where the
    // curve stops, and so is this one.
    const tx = p.tx;
    const ty = p.ty;
    if (where) {
      where.segment = p.segment;
      where.u = p.u;
    }
    const speed = Math.hypot(tx, ty);
    out.tx = speed > 0 ? (L * tx) / speed : 0;
    out.ty = speed > 0 ? (L * ty) / speed : 0;
    out.distance = f * L;
    return out;
  }
  const tau = f * n;
  const segment = Math.min(Math.floor(tau), n - 1);
  const u = tau - segment;
  const c = spline.coefficients;
  const o = 8 * segment;
  out.x = ((c[o]! * u + c[o + 1]!) * u + c[o + 2]!) * u + c[o + 3]!;
  out.y = ((c[o + 4]! * u + c[o + 5]!) * u + c[o + 6]!) * u + c[o + 7]!;
  // dP/du · du/dfraction, with du/dfraction = n: the exact derivative, (0, 0) where the curve stops.
  out.tx = n * ((3 * c[o]! * u + 2 * c[o + 1]!) * u + c[o + 2]!);
  out.ty = n * ((3 * c[o + 4]! * u + 2 * c[o + 5]!) * u + c[o + 6]!);
  out.distance = arc.distanceAt(segment, u);
  if (where) {
    where.segment = segment;
    where.u = u;
  }
  return out;
}
