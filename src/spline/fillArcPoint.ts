import type { ArcPoint } from './arcLength';

/** A tangent this small relative to the segment's derivative scale is zero to rounding. */
const ZERO_TANGENT = 1e-9;

/**
 * Writes the point at (segment, u) of the spline with these coefficients into `out`: position, exact tangent,
 * direction of travel (see limitAngle where the tangent vanishes) and the given arc distance.
 * @param coefficients power-basis coefficients, 8 per segment; segmentCount of them.
 */
export function fillArcPoint(
  out: ArcPoint,
  coefficients: Float64Array,
  segmentCount: number,
  segment: number,
  u: number,
  distance: number,
): ArcPoint {
  const c = coefficients;
  const o = 8 * segment;
  const ax = c[o]!;
  const bx = c[o + 1]!;
  const cx = c[o + 2]!;
  const ay = c[o + 4]!;
  const by = c[o + 5]!;
  const cy = c[o + 6]!;
  out.x = ((ax * u + bx) * u + cx) * u + c[o + 3]!;
  out.y = ((ay * u + by) * u + cy) * u + c[o + 7]!;
  const tx = (3 * ax * u + 2 * bx) * u + cx;
  const ty = (3 * ay * u + 2 * by) * u + cy;
  out.segment = segment;
  out.u = u;
  out.distance = distance;
  // The rare branch is a function of its own so that this one stays small enough for V8 to inline it into
  // at(s): a call that is not inlined passes every number as a heap-allocated box.
  if (Math.abs(tx) + Math.abs(ty) > ZERO_TANGENT * tangentScale(c, o)) {
    out.tx = tx;
    out.ty = ty;
    out.angle = Math.atan2(ty, tx);
  } else fillLimit(out, c, segmentCount, segment, u);
  return out;
}

/** |3a| + |2b| + |c| over both coordinates: the scale of P′ on [0, 1] for the segment at offset o. */
function tangentScale(c: Float64Array, o: number): number {
  return (
    Math.abs(3 * c[o]!) +
    Math.abs(2 * c[o + 1]!) +
    Math.abs(c[o + 2]!) +
    Math.abs(3 * c[o + 4]!) +
    Math.abs(2 * c[o + 5]!) +
    Math.abs(c[o + 6]!)
  );
}

/** Where the tangent is zero to rounding: no tangent, and the limit direction of travel. */
function fillLimit(out: ArcPoint, c: Float64Array, segmentCount: number, segment: number, u: number): void {
  out.tx = 0;
  out.ty = 0;
  out.angle = limitAngle(c, segmentCount, segment, u);
}

/**
 * The direction of travel where P′ vanishes: at a cusp P′(u + h) ≈ P″·h, so the outgoing direction is P″
 * (the incoming −P″ at u = 1); where P″ vanishes too, P′ ≈ 3a·h², direction a. A segment that is a single
 * point takes the nearest neighbouring segment's end direction.
 */
function limitAngle(c: Float64Array, segmentCount: number, segment: number, u: number): number {
  const own = segmentLimit(c, segment, u);
  if (!Number.isNaN(own)) return own;
  for (let step = 1; step < segmentCount; step++) {
    const before = segment - step >= 0 ? segmentLimit(c, segment - step, 1) : NaN;
    const after = segment + step < segmentCount ? segmentLimit(c, segment + step, 0) : NaN;
    const first = u < 0.5 ? before : after;
    const second = u < 0.5 ? after : before;
    if (!Number.isNaN(first)) return first;
    if (!Number.isNaN(second)) return second;
  }
  return 0;
}

/** The direction of travel at (segment, u) from P′, P″ or P‴ in turn; NaN when the segment is a point. */
function segmentLimit(c: Float64Array, segment: number, u: number): number {
  const o = 8 * segment;
  const ax = c[o]!;
  const bx = c[o + 1]!;
  const cx = c[o + 2]!;
  const ay = c[o + 4]!;
  const by = c[o + 5]!;
  const cy = c[o + 6]!;
  const scale = tangentScale(c, o);
  if (!(scale > 0)) return NaN;
  const tiny = ZERO_TANGENT * scale;
  const tx = (3 * ax * u + 2 * bx) * u + cx;
  const ty = (3 * ay * u + 2 * by) * u + cy;
  if (Math.abs(tx) + Math.abs(ty) > tiny) return Math.atan2(ty, tx);
  const sign = u < 1 ? 1 : -1;
  const sx = sign * (6 * ax * u + 2 * bx);
  const sy = sign * (6 * ay * u + 2 * by);
  if (Math.abs(sx) + Math.abs(sy) > tiny) return Math.atan2(sy, sx);
  return Math.atan2(ay, ax);
}
