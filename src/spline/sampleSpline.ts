import type { Spline } from './types';

/**
 * Samples every segment at u = j/grain, j = 0 … grain, sharing each joint once:
 * 2·(segmentCount·grain + 1) numbers, x and y interleaved, world px. A joint is taken as the start of the
 * next segment. No segments give an empty array.
 * Loops over the coefficient array only; allocates nothing but the result (and nothing when `out` fits).
 * @param grain samples per segment, an integer ≥ 1.
 * @param out optional buffer to reuse; if it holds at least the needed length, the samples are written
 *   into it and it (or a view of its first part) is returned.
 * @throws RangeError if grain is not an integer ≥ 1.
 */
export function sampleSpline(spline: Spline, grain: number, out?: Float64Array): Float64Array {
  if (!Number.isInteger(grain) || grain < 1) {
    throw new RangeError(`Grain must be an integer ≥ 1 (samples per segment); got ${String(grain)}.`);
  }
  const count = spline.segmentCount;
  if (count === 0) return out === undefined ? new Float64Array(0) : out.subarray(0, 0);
  const length = 2 * (count * grain + 1);
  let result: Float64Array;
  if (out === undefined || out.length < length) result = new Float64Array(length);
  else result = out.length === length ? out : out.subarray(0, length);
  const c = spline.coefficients;
  const step = 1 / grain;
  let w = 0;
  for (let s = 0; s < count; s++) {
    const o = 8 * s;
    const ax = c[o]!,
      bx = c[o + 1]!,
      cx = c[o + 2]!,
      dx = c[o + 3]!;
    const ay = c[o + 4]!,
      by = c[o + 5]!,
      cy = c[o + 6]!,
      dy = c[o + 7]!;
    result[w++] = dx;
    result[w++] = dy;
    for (let j = 1; j < grain; j++) {
      const u = j * step;
      result[w++] = ((ax * u + bx) * u + cx) * u + dx;
      result[w++] = ((ay * u + by) * u + cy) * u + dy;
    }
  }
  // The end of the last segment, u = 1.
  const o = 8 * (count - 1);
  result[w++] = c[o]! + c[o + 1]! + c[o + 2]! + c[o + 3]!;
  result[w] = c[o + 4]! + c[o + 5]! + c[o + 6]! + c[o + 7]!;
  return result;
}
