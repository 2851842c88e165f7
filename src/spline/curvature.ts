import type { Spline } from './types';

/**
 * The signed curvature κ(u) of a segment, 1/px: κ = (x′y″ − y′x″) / |P′|³ (positive turning from +x
 * towards +y). 0 where the curve stops (P′ = 0), where κ is undefined.
 * @param u the segment parameter, u ∈ [0, 1] (not clamped).
 */
export function curvature(spline: Spline, segment: number, u: number): number {
  const c = spline.coefficients;
  const o = 8 * segment;
  const dx = (3 * c[o]! * u + 2 * c[o + 1]!) * u + c[o + 2]!;
  const dy = (3 * c[o + 4]! * u + 2 * c[o + 5]!) * u + c[o + 6]!;
  const ddx = 6 * c[o]! * u + 2 * c[o + 1]!;
  const ddy = 6 * c[o + 4]! * u + 2 * c[o + 5]!;
  const speed2 = dx * dx + dy * dy;
  if (!(speed2 > 0)) return 0;
  return (dx * ddy - dy * ddx) / (speed2 * Math.sqrt(speed2));
}

/**
 * The teeth of a curvature comb, as CAD tools draw it: at `teeth` + 1 equally spaced u of every segment,
 * the curve point P and the tip P − scale·κ·N, with N the unit normal (−y′, x′)/|P′|, so a tooth points
 * away from the centre of curvature and its length is proportional to κ. A C² joint has an unbroken comb;
 * a C¹ joint shows a step in the tooth lengths.
 * Writes 4 numbers per tooth, [px, py, tipX, tipY], segment by segment, into `out` (grown when too small)
 * and returns the array holding them (length 4 · segmentCount · (teeth + 1)).
 * @param teeth comb teeth per segment, integer ≥ 1.
 * @param scale px of tooth per unit of κ (1/px), e.g. 2000 px².
 */
export function curvatureComb(spline: Spline, teeth: number, scale: number, out?: Float64Array): Float64Array {
  const per = teeth + 1;
  const size = 4 * spline.segmentCount * per;
  const buffer = out && out.length >= size ? out : new Float64Array(size);
  const c = spline.coefficients;
  let w = 0;
  for (let s = 0; s < spline.segmentCount; s++) {
    const o = 8 * s;
    for (let k = 0; k < per; k++) {
      const u = k / teeth;
      const x = ((c[o]! * u + c[o + 1]!) * u + c[o + 2]!) * u + c[o + 3]!;
      const y = ((c[o + 4]! * u + c[o + 5]!) * u + c[o + 6]!) * u + c[o + 7]!;
      const dx = (3 * c[o]! * u + 2 * c[o + 1]!) * u + c[o + 2]!;
      const dy = (3 * c[o + 4]! * u + 2 * c[o + 5]!) * u + c[o + 6]!;
      const speed = Math.hypot(dx, dy);
      // Where the curve stops (speed 0) the tip below is P itself and len is not read.
      const len = -scale * curvature(spline, s, u);
      buffer[w++] = x;
      buffer[w++] = y;
      buffer[w++] = speed > 0 ? x + (len * -dy) / speed : x;
      buffer[w++] = speed > 0 ? y + (len * dx) / speed : y;
    }
  }
  return buffer.subarray(0, size);
}
