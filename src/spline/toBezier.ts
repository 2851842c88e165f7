import type { Spline } from './types';

/**
 * The exact cubic Bézier control points of every segment, 8 numbers per segment
 * [P0x, P0y, P1x, P1y, P2x, P2y, P3x, P3y], world px — for SVG `C` commands and the like.
 * From P(u) = a u³ + b u² + c u + d: P0 = d, P1 = d + c/3, P2 = d + (2c + b)/3, P3 = a + b + c + d.
 */
export function bezierControlPoints(spline: Spline): Float64Array {
  const c = spline.coefficients;
  const count = spline.segmentCount;
  const out = new Float64Array(8 * count);
  for (let s = 0; s < count; s++) {
    const o = 8 * s;
    for (let axis = 0; axis < 2; axis++) {
      const i = o + 4 * axis;
      const a = c[i]!,
        b = c[i + 1]!,
        cc = c[i + 2]!,
        d = c[i + 3]!;
      out[o + axis] = d;
      out[o + 2 + axis] = d + cc / 3;
      out[o + 4 + axis] = d + (2 * cc + b) / 3;
      out[o + 6 + axis] = a + b + cc + d;
    }
  }
  return out;
}
