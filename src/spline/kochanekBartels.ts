import { writeHermite } from './hermite';
import type { ResolvedOptions } from './resolveOptions';

/**
 * The four chord weights of Kochanek–Bartels at control point j, written to out[0 … 3]: the tangent leaving
 * P_j is out[0]·(P_j − P_{j−1}) + out[1]·(P_{j+1} − P_j), the tangent arriving at P_j is
 * out[2]·(P_j − P_{j−1}) + out[3]·(P_{j+1} − P_j), with (Kochanek & Bartels 1984, "Interpolating splines
 * with local tension, continuity, and bias control", eqs. 8–9)
 * out[0] = (1−T)(1+B)(1+C)/2, out[1] = (1−T)(1−B)(1−C)/2, out[2] = (1−T)(1+B)(1−C)/2, out[3] = (1−T)(1−B)(1+C)/2.
 * T, C, B are the point's override (tcb[j]) where given, else the curve's `kb`.
 */
export function kbWeights(resolved: ResolvedOptions, j: number, out: Float64Array): void {
  const own = resolved.tcb[j];
  const t = own?.tension ?? resolved.kb.tension;
  const c = own?.continuity ?? resolved.kb.continuity;
  const b = own?.bias ?? resolved.kb.bias;
  const h = (1 - t) / 2;
  out[0] = h * (1 + b) * (1 + c);
  out[1] = h * (1 - b) * (1 - c);
  out[2] = h * (1 + b) * (1 - c);
  out[3] = h * (1 - b) * (1 + c);
}

/**
 * Kochanek–Bartels over the window points E: segment i is the Hermite segment from W₁ = E[i+1] to
 * W₂ = E[i+2] (control points j and j + 1, where E[k] is point k − offset, mod n when closed) with the tangent
 * leaving P_j and the tangent arriving at P_{j+1}. Uniform in u: the paper's adjustment for unequal key
 * spacing in time is not applied (keys here are points, not frames).
 */
export function fillKochanekBartels(
  out: Float64Array,
  count: number,
  ex: Float64Array,
  ey: Float64Array,
  offset: number,
  n: number,
  resolved: ResolvedOptions,
): void {
  const left = new Float64Array(4);
  const right = new Float64Array(4);
  for (let i = 0; i < count; i++) {
    const j = (i + 1 - offset) % n;
    kbWeights(resolved, j, left);
    kbWeights(resolved, (j + 1) % n, right);
    const o = 8 * i;
    for (let axis = 0; axis < 2; axis++) {
      const e = axis === 0 ? ex : ey;
      const w0 = e[i]!,
        w1 = e[i + 1]!,
        w2 = e[i + 2]!,
        w3 = e[i + 3]!;
      const m1 = left[0]! * (w1 - w0) + left[1]! * (w2 - w1);
      const m2 = right[2]! * (w2 - w1) + right[3]! * (w3 - w2);
      writeHermite(out, o + 4 * axis, w1, w2, m1, m2);
    }
  }
}
