import * as polygon from './controlPolygonLength';
import type { Measure, MeasuredTable } from './measure';
import * as integral from './speedIntegral';
import * as zeros from './speedZeros';

// Bound once at load: see speedIntegral.ts on why hot paths do not call through an imported name.
const { controlPolygonLength } = polygon;
const { speedIntegral, speedIntegrals } = integral;
const { speedZeros } = zeros;

/**
 * Table entries per segment for the exact methods. Shorter entries make the s → u inversion cheaper but the
 * table dearer: on the benchmark's 1,000-point paths, 2 made parameterize 15–35% faster than 4 and at(s)
 * 7–16% slower (interleaved runs in one process), both well inside their targets.
 */
const SUBDIVISIONS = 2;
/** Per segment, the complex zeros of P′ (Re z₁, Im z₁, Re z₂, Im z₂; see speedZeros) for speedIntegral. */
const ZEROS = 4;
/** Newton stops when the arc-distance residual is below this fraction of the entry's length. */
const NEWTON_TOLERANCE = 1e-12;
const NEWTON_MAX_STEPS = 60;

/**
 * 'gauss': each entry by speedIntegral's adaptive Gauss–Legendre rule, whose order and bisections come from a
 * proven error bound, within the tolerance relative to the segment's control polygon.
 */
function measureGauss(table: MeasuredTable, segment: number): void {
  const { coefficients: c, per } = table;
  const o = 8 * segment;
  speedZeros(c, o, table.segmentData, ZEROS * segment);
  const tolerance = table.tolerance * controlPolygonLength(c, o);
  speedIntegrals(c, o, table.segmentData, ZEROS * segment, 0, 1, per, tolerance, table.lengths, segment * per);
}

/** ∫ from u0 to v of |P′(u)| du by the bounded Gauss rule, within the table's tolerance relative to `sub`. */
function gaussPartial(table: MeasuredTable, segment: number, u0: number, v: number, sub: number): number {
  const { coefficients, segmentData } = table;
  return speedIntegral(coefficients, 8 * segment, segmentData, ZEROS * segment, u0, v, table.tolerance * sub);
}

/** Newton on the arc distance inside the whole entry: see newtonBetween. */
function newtonInvert(table: MeasuredTable, segment: number, u0: number, u1: number, r: number, sub: number): number {
  return newtonBetween(table, segment, u0, u1, r, sub, u0, 0);
}

/** Steps start from a known end when the target is within this fraction of the span from it. */
const NEAR_END = 0.2;

/**
 * The u ∈ [ua, u1] at arc distance r from u0, where ua's distance ra ≤ r is known: Chebyshev's method (the
 * second-order Taylor step, Newton's with the curvature term) safeguarded by bisection. It starts from ua or
 * u1 when r is near either, else from the cubic Hermite interpolant of u(r) on [ua, u1], whose end slopes
 * du/dr are the reciprocal speeds there (the chord where that is not monotone: Fritsch and Carlson's
 * condition, both slopes ≤ 3 in units of the chord), integrated from the nearer end. Each step integrates
 * only its own correction.
 *
 * The step δ from u solves s(u) + s′·δ + ½·s″·δ² = r, so Taylor's remainder bounds its error by
 * |s‴(ξ)|·|δ|³/6. With v = |P′|, s′ = v, s″ = P′·P″/v and s‴ = (|P″|² + P′·P‴)/v − (P′·P″)²/v³, so
 * |s‴| ≤ 2·K²/m + |P‴| where K bounds |P″| and m > 0 bounds v from below between u and u + δ. When that
 * bound is within the Newton tolerance the step is taken without measuring the result: usually one or two
 * integrals per call, none for a short step along a sweep.
 */
function newtonBetween(
  table: MeasuredTable,
  segment: number,
  _u0: number,
  u1: number,
  r: number,
  sub: number,
  ua: number,
  ra: number,
): number {
  const { coefficients: c, segmentData } = table;
  const o = 8 * segment;
  const z = ZEROS * segment;
  // P′(u) = (p2·u + p1)·u + p0 per coordinate; P″ = 2·p2·u + p1; P‴ = 2·p2.
  const px2 = 3 * c[o]!;
  const px1 = 2 * c[o + 1]!;
  const px0 = c[o + 2]!;
  const py2 = 3 * c[o + 4]!;
  const py1 = 2 * c[o + 5]!;
  const py0 = c[o + 6]!;
  const tol = table.tolerance * sub;
  const eps = NEWTON_TOLERANCE * sub;
  const ax2 = 2 * Math.abs(px2);
  const ay2 = 2 * Math.abs(py2);
  const third = Math.sqrt(ax2 * ax2 + ay2 * ay2);
  const w = u1 - ua;
  const span = sub - ra;
  const t = span > 0 ? (r - ra) / span : 0;
  let u: number;
  let f: number;
  if (t <= NEAR_END) {
    u = ua;
    f = ra;
  } else if (t >= 1 - NEAR_END) {
    u = u1;
    f = sub;
  } else {
    u = ua + w * t;
    const ax = (px2 * ua + px1) * ua + px0;
    const ay = (py2 * ua + py1) * ua + py0;
    const bx = (px2 * u1 + px1) * u1 + px0;
    const by = (py2 * u1 + py1) * u1 + py0;
    // Slopes of h(t) = (u − ua)/w at t = 0 and 1: span / (w · speed).
    const m0 = span / (w * Math.sqrt(ax * ax + ay * ay));
    const m1 = span / (w * Math.sqrt(bx * bx + by * by));
    if (m0 <= 3 && m1 <= 3) {
      const t1 = 1 - t;
      // Hermite basis: h = t²(3 − 2t) + m0·t·(1 − t)² − m1·t²·(1 − t).
      u = ua + w * (t * t * (3 - 2 * t) + t * t1 * (m0 * t1 - m1 * t));
    }
    f =
      u - ua <= u1 - u
        ? ra + speedIntegral(c, o, segmentData, z, ua, u, tol)
        : sub - speedIntegral(c, o, segmentData, z, u, u1, tol);
  }
  let lo = ua;
  let hi = u1;
  for (let step = 0; step < NEWTON_MAX_STEPS; step++) {
    const g = f - r;
    if (Math.abs(g) <= eps) break;
    if (g > 0) hi = u;
    else lo = u;
    if (hi - lo <= 4 * Number.EPSILON) break;
    const dx = (px2 * u + px1) * u + px0;
    const dy = (py2 * u + py1) * u + py0;
    const ex = 2 * px2 * u + px1;
    const ey = 2 * py2 * u + py1;
    const v = Math.sqrt(dx * dx + dy * dy);
    // δ of ½·s″·δ² + v·δ + g = 0 nearest 0, in the form without cancellation; Newton's where it has none.
    const disc = v * v - (2 * g * (dx * ex + dy * ey)) / v;
    const delta = disc >= 0 ? (-2 * g) / (v + Math.sqrt(disc)) : -g / v;
    // At zero speed (a cusp) the step is infinite or NaN and fails the bracket test: bisect.
    let next = u + delta;
    if (next > lo && next < hi) {
      const d = Math.abs(delta);
      const kx = Math.abs(ex) + ax2 * d;
      const ky = Math.abs(ey) + ay2 * d;
      const k = Math.sqrt(kx * kx + ky * ky);
      const m = v - k * d;
      if (m > 0 && disc >= 0 && ((2 * k * k) / m + third) * d * d * d <= 6 * eps) return next;
    } else {
      next = 0.5 * (lo + hi);
    }
    f += speedIntegral(c, o, segmentData, z, u, next, tol);
    u = next;
  }
  return u;
}

/** The 'gauss' method; its partial and invert serve every exact method. */
export const GAUSS_MEASURE: Measure = {
  entries: () => SUBDIVISIONS,
  segmentDataSize: ZEROS,
  measureSegment: measureGauss,
  partial: gaussPartial,
  invert: newtonInvert,
  invertFrom: newtonBetween,
};
