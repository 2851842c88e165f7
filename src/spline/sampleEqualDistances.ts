import { newArcPoint, type ArcLength } from './arcLength';
import { CumulativeTable } from './cumulativeTable';

const point = newArcPoint();

/**
 * Writes the points at arc distances s_k = k · step, k = 0 … count − 1 (clamped to [0, length]) into `out`,
 * x/y interleaved from out[0] (2 · count numbers; world px); with `lastAtEnd` the last one is the path's end
 * exactly (k · step may round past or short of it). One sweep along the arc table: the distances only grow,
 * so the table entry is found by stepping forward, never by a search, and inside an entry each point is
 * inverted from the one before (Newton from a Hermite guess, see gaussMeasure.ts) — the same accuracy as
 * `at(s)`, at a fraction of its cost per point. Allocates nothing. With `from` > 0 only k = from … count − 1
 * are written (the rest of `out` is left as it is), so that a long run can be split across calls; with
 * `stride` > 1 only those k that are multiples of it (for a picture that cannot tell points closer than
 * `stride` steps apart: see PathModel.setViewport).
 * @throws RangeError when the path has no segments, step is negative or not finite, stride is not a whole
 * number ≥ 1, or out is too short.
 */
export function sampleEqualDistances(
  arc: ArcLength,
  step: number,
  count: number,
  out: Float64Array,
  lastAtEnd = false,
  from = 0,
  stride = 1,
): void {
  if (!(Number.isInteger(stride) && stride >= 1)) {
    throw new RangeError(`The stride between samples written must be a whole number ≥ 1, got ${stride}.`);
  }
  // The first k ≥ from that is a multiple of the stride.
  if (stride > 1) from += (stride - (from % stride)) % stride;
  if (count <= from) return;
  if (!(step >= 0 && Number.isFinite(step))) {
    throw new RangeError(`The step between samples must be a finite number ≥ 0 px, got ${step}.`);
  }
  if (out.length < 2 * count) {
    throw new RangeError(`The buffer holds ${out.length} numbers; ${count} samples need ${2 * count}.`);
  }
  if (!(arc instanceof CumulativeTable)) {
    for (let k = from; k < count; k += stride) {
      arc.at(lastAtEnd && k === count - 1 ? arc.length : k * step, point);
      out[2 * k] = point.x;
      out[2 * k + 1] = point.y;
    }
    return;
  }
  const { cumulative, lengths, length, per, coefficients: c, measure } = arc;
  const n = lengths.length;
  if (n === 0) throw new RangeError('The path has no segments: it needs more control points.');
  let j = 0;
  if (from > 0) {
    // Largest node j with cumulative[j] ≤ the first distance: searched once, then stepped forward as below.
    const d0 = Math.min(from * step, length);
    let hi = n - 1;
    while (j < hi) {
      const mid = (j + hi + 1) >> 1;
      if (cumulative[mid]! <= d0) j = mid;
      else hi = mid - 1;
    }
  }
  /** The previous point's entry, u and distance into that entry (−1: none yet). */
  let lastEntry = -1;
  let lastU = 0;
  let lastR = 0;
  for (let k = from; k < count; k += stride) {
    const s = lastAtEnd && k === count - 1 ? length : k * step;
    const d = s > 0 ? (s < length ? s : length) : 0;
    // Largest node j ∈ [0, n − 1] with cumulative[j] ≤ d, as at(s) finds it, by stepping forward.
    while (j < n - 1 && cumulative[j + 1]! <= d) j++;
    const segment = (j / per) | 0;
    const e = j - segment * per;
    const u0 = e / per;
    const u1 = (e + 1) / per;
    const sub = lengths[j]!;
    const r = d - cumulative[j]!;
    let u: number;
    if (!(sub > 0)) u = d >= length ? u1 : u0;
    else if (lastEntry === j && lastR <= r) u = measure.invertFrom(arc, segment, u0, u1, r, sub, lastU, lastR);
    else u = measure.invert(arc, segment, u0, u1, r, sub);
    lastEntry = j;
    lastU = u;
    lastR = r;
    const o = 8 * segment;
    out[2 * k] = ((c[o]! * u + c[o + 1]!) * u + c[o + 2]!) * u + c[o + 3]!;
    out[2 * k + 1] = ((c[o + 4]! * u + c[o + 5]!) * u + c[o + 6]!) * u + c[o + 7]!;
  }
}
