import type { Spline } from '../spline';

/**
 * Rewrites, in place, the samples of segments first … last (inclusive; on a closed curve the run may wrap
 * past the last segment), with sampleSpline's layout: `grain` samples per segment at u = j · (1/grain), joints
 * once, x/y interleaved. That u is sampleSpline's, so that the samples are those of a full sampling bit for bit
 * (j/grain differs from it in the last bit at some grains, e.g. 5).
 */
export function resample(spline: Spline, grain: number, first: number, last: number, out: Float64Array): void {
  const count = spline.segmentCount;
  const c = spline.coefficients;
  const step = 1 / grain;
  for (let r = first; r <= last; r++) {
    const seg = r % count;
    const o = 8 * seg;
    const ax = c[o]!,
      bx = c[o + 1]!,
      cx = c[o + 2]!,
      dx = c[o + 3]!;
    const ay = c[o + 4]!,
      by = c[o + 5]!,
      cy = c[o + 6]!,
      dy = c[o + 7]!;
    let w = 2 * seg * grain;
    // Samples j = 0 … grain − 1 of the segment; the joint at j = grain is the next segment's start.
    for (let j = 0; j < grain; j++) {
      const u = j * step;
      out[w++] = ((ax * u + bx) * u + cx) * u + dx;
      out[w++] = ((ay * u + by) * u + cy) * u + dy;
    }
    if (seg === count - 1) {
      out[w++] = ax + bx + cx + dx;
      out[w] = ay + by + cy + dy;
    }
  }
}
