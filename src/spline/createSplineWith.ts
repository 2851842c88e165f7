// Building a spline from its control points, with the code of the kinds that have a module of their own
// passed in (KindFills): the windowed kinds (cardinal, blended-parabola, b-spline, catmull-rom at α = 0) and
// Bézier are here. createSpline.ts passes every kind; a bundle that imports only this leaves the others out.
import { basisFor, DEFAULT_TENSION, type Basis } from './bases';
import type { fillCatmullRom } from './catmullRomAlpha';
import { isClosed } from './isClosed';
import type { fillKochanekBartels } from './kochanekBartels';
import type { fillNatural } from './naturalSpline';
import { resolveOptions } from './resolveOptions';
import { segmentCountFor } from './segmentCountFor';
import { FILLED_KINDS, type Point, type Spline, type SplineOptions } from './types';
import { splineFromCoefficients } from './splineFromCoefficients';
import { windowPoints } from './windowPoints';

export { FILLED_KINDS, splineFromCoefficients };

/** The fill of each of FILLED_KINDS, where it is loaded. */
export interface KindFills {
  readonly natural?: typeof fillNatural;
  readonly 'kochanek-bartels'?: typeof fillKochanekBartels;
  readonly 'catmull-rom'?: typeof fillCatmullRom;
}

/** The fill of `kind` in `fills`. @throws RangeError when it is not there. */
function fillOf<K extends keyof KindFills>(fills: KindFills, kind: K): NonNullable<KindFills[K]> {
  const fill = fills[kind];
  if (!fill) throw new RangeError(`The '${kind}' curve is not loaded.`);
  return fill;
}

/**
 * createSpline with the fills of `fills` only (see createSpline for the kinds).
 * @throws as createSpline, and a RangeError for a kind whose fill `fills` lacks.
 */
export function createSplineWith(fills: KindFills, points: readonly Point[], options: SplineOptions): Spline {
  const resolved = resolveOptions(options);
  const n = points.length;
  const xs = new Float64Array(n);
  const ys = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    // Typed as Point, but a JS caller's array may hold holes, null or numbers.
    const entry: unknown = points[i];
    if (typeof entry !== 'object' || entry === null) {
      throw new TypeError(`Point ${i} is missing; every control point must be an {x, y} object.`);
    }
    const p = entry as Point;
    if (!Number.isFinite(p.x) || !Number.isFinite(p.y)) {
      throw new RangeError(
        `Point ${i} has a non-finite coordinate (x = ${String(p.x)}, y = ${String(p.y)}); ` +
          'every coordinate must be a finite number.',
      );
    }
    xs[i] = p.x;
    ys[i] = p.y;
  }
  const count = segmentCountFor(n, resolved);
  const coefficients = new Float64Array(8 * count);
  const closed = isClosed(n, resolved);
  if (count === 0) return splineFromCoefficients(coefficients);
  const { kind } = resolved;
  if (kind === 'bezier') {
    fillBezier(coefficients, count, xs, ys, closed);
  } else if (kind === 'natural') {
    fillOf(fills, kind)(coefficients, xs, ys, closed);
  } else {
    const { ex, ey, offset } = windowPoints(xs, ys, closed, resolved.ends);
    if (kind === 'kochanek-bartels') {
      fillOf(fills, kind)(coefficients, count, ex, ey, offset, n, resolved);
    } else if (kind === 'catmull-rom' && resolved.alpha > 0) {
      fillOf(fills, kind)(coefficients, count, ex, ey, resolved.alpha);
    } else {
      // α = 0 is the uniform Catmull-Rom: exactly cardinal at τ = 0.5 (as d3's curveCatmullRom.alpha(0)).
      const basis = kind === 'catmull-rom' ? basisFor('cardinal', DEFAULT_TENSION) : basisFor(kind, resolved.tension);
      fillWindowed(coefficients, count, ex, ey, basis);
    }
  }
  return splineFromCoefficients(coefficients);
}

/** Applies the basis to every window of the extended points. */
function fillWindowed(out: Float64Array, count: number, ex: Float64Array, ey: Float64Array, basis: Basis): void {
  for (let i = 0; i < count; i++) {
    applyBasis(out, 8 * i, basis, ex, i);
    applyBasis(out, 8 * i + 4, basis, ey, i);
  }
}

/** Writes [a, b, c, d] of one coordinate at out[o…o+3] for the window e[w … w+3]. */
function applyBasis(out: Float64Array, o: number, basis: Basis, e: Float64Array, w: number): void {
  const [r0, r1, r2, r3] = basis.matrix;
  const { divisor } = basis;
  const p0 = e[w]!,
    p1 = e[w + 1]!,
    p2 = e[w + 2]!,
    p3 = e[w + 3]!;
  out[o] = (r0[0] * p0 + r0[1] * p1 + r0[2] * p2 + r0[3] * p3) / divisor;
  out[o + 1] = (r1[0] * p0 + r1[1] * p1 + r1[2] * p2 + r1[3] * p3) / divisor;
  out[o + 2] = (r2[0] * p0 + r2[1] * p1 + r2[2] * p2 + r2[3] * p3) / divisor;
  out[o + 3] = (r3[0] * p0 + r3[1] * p1 + r3[2] * p2 + r3[3] * p3) / divisor;
}

/** Piecewise Bézier over P₀ … Pₙ₋₁ (open) or P₀ … Pₙ₋₁, P₀ (closed). */
function fillBezier(out: Float64Array, count: number, xs: Float64Array, ys: Float64Array, closed: boolean): void {
  const n = xs.length;
  const last = closed ? n : n - 1; // index of the final point in the (possibly wrapped) sequence
  for (let k = 0; k < count; k++) {
    const start = 3 * k;
    const degree = Math.min(3, last - start);
    bezierPiece(out, 8 * k, xs, start, degree, n);
    bezierPiece(out, 8 * k + 4, ys, start, degree, n);
  }
}

/**
 * Power-basis coefficients of one coordinate of a Bézier piece of degree 1, 2 or 3 starting at p[start]
 * (indices mod n for the closing point). Lower degrees are exact cubics with a = 0 (and b = 0):
 * quadratic Q₀ + 2(Q₁ − Q₀)u + (Q₀ − 2Q₁ + Q₂)u², linear Q₀ + (Q₁ − Q₀)u.
 */
function bezierPiece(out: Float64Array, o: number, p: Float64Array, start: number, degree: number, n: number): void {
  const q0 = p[start % n]!;
  const q1 = p[(start + 1) % n]!;
  if (degree === 1) {
    out[o] = 0;
    out[o + 1] = 0;
    out[o + 2] = q1 - q0;
    out[o + 3] = q0;
    return;
  }
  const q2 = p[(start + 2) % n]!;
  if (degree === 2) {
    out[o] = 0;
    out[o + 1] = q0 - 2 * q1 + q2;
    out[o + 2] = 2 * (q1 - q0);
    out[o + 3] = q0;
    return;
  }
  const q3 = p[(start + 3) % n]!;
  // Rows of the Bézier matrix [[-1,3,-3,1],[3,-6,3,0],[-3,3,0,0],[1,0,0,0]].
  out[o] = -q0 + 3 * q1 - 3 * q2 + q3;
  out[o + 1] = 3 * q0 - 6 * q1 + 3 * q2;
  out[o + 2] = -3 * q0 + 3 * q1;
  out[o + 3] = q0;
}
