// Where along the curve the pointer is: the (segment, u) a hover scrubs the math view to.
import type { Spline } from '../spline';

/** A place on the spline: segment index and u ∈ [0, 1]. */
export interface CurvePlace {
  segment: number;
  u: number;
}

/**
 * The place on the curve nearest to (x, y) world px, within `radius` world px of the sampled polyline,
 * or null. The nearest chord of the samples gives a first u (sample j is segment ⌊j/grain⌋ at
 * u = (j mod grain)/grain); three Newton steps on (P(u) − q)·P′(u) = 0 then make it the exact foot on the
 * curve, clamped to [0, 1].
 * @param samples the model's polyline, x/y interleaved, `grain` samples per segment, joints once.
 */
export function nearestPlace(
  spline: Spline,
  samples: Float64Array,
  grain: number,
  x: number,
  y: number,
  radius: number,
  out: CurvePlace = { segment: 0, u: 0 },
): CurvePlace | null {
  const count = samples.length / 2 - 1;
  if (count < 1 || spline.segmentCount === 0) return null;
  let best = -1;
  let bestD = radius * radius;
  let bestT = 0;
  for (let k = 0; k < count; k++) {
    const o = 2 * k;
    const ax = samples[o]!,
      ay = samples[o + 1]!;
    const dx = samples[o + 2]! - ax,
      dy = samples[o + 3]! - ay;
    const len2 = dx * dx + dy * dy;
    const t = len2 > 0 ? Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / len2)) : 0;
    const d = (ax + t * dx - x) ** 2 + (ay + t * dy - y) ** 2;
    if (d <= bestD) {
      bestD = d;
      best = k;
      bestT = t;
    }
  }
  if (best < 0) return null;
  const segment = Math.min(Math.floor(best / grain), spline.segmentCount - 1);
  let u = Math.min(1, (best - segment * grain + bestT) / grain);
  const c = spline.coefficients;
  const o = 8 * segment;
  for (let i = 0; i < 3; i++) {
    const px = ((c[o]! * u + c[o + 1]!) * u + c[o + 2]!) * u + c[o + 3]! - x;
    const py = ((c[o + 4]! * u + c[o + 5]!) * u + c[o + 6]!) * u + c[o + 7]! - y;
    const dx = (3 * c[o]! * u + 2 * c[o + 1]!) * u + c[o + 2]!;
    const dy = (3 * c[o + 4]! * u + 2 * c[o + 5]!) * u + c[o + 6]!;
    const ddx = 6 * c[o]! * u + 2 * c[o + 1]!;
    const ddy = 6 * c[o + 4]! * u + 2 * c[o + 5]!;
    const f = px * dx + py * dy;
    const df = dx * dx + dy * dy + px * ddx + py * ddy;
    if (!(df > 0)) break;
    u = Math.max(0, Math.min(1, u - f / df));
  }
  out.segment = segment;
  out.u = u;
  return out;
}
