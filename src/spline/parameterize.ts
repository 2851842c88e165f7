import { adaptiveSimpson, type Integrand } from './integrate';
import { speedIntegral, speedIntegrals } from './speedIntegral';
import { speedZeros } from './speedZeros';
import { speedMinima } from './speedMinima';
import type { Spline } from './types';

/** How the arc-length table is integrated. */
export const ARC_METHODS = ['simpson', 'gauss', 'chords'] as const;
export type ArcMethod = (typeof ARC_METHODS)[number];

export interface ParameterizeOptions {
  /**
   * 'gauss' (default): adaptive Gauss–Legendre on |P′(u)| whose order and bisections are chosen from a proven
   * error bound (speedIntegral.ts). 'simpson': adaptive Simpson on |P′(u)|, split at the speed minima.
   * 'chords': summed chord lengths of a sampled polyline, as three.js does (approximate; kept for comparison).
   * The default is gauss because it is the faster at equal accuracy: `npm run bench` prints both, and the
   * README records the figures.
   */
  method?: ArcMethod;
  /**
   * Relative tolerance of each segment's length, in (0, 1e-3]; default 1e-10. Exact methods only. It is
   * taken relative to the segment's Bézier control polygon, which is at least its length; for 'gauss' it is
   * a proven bound on the error (up to rounding), for 'simpson' the rule's own estimate.
   */
  tolerance?: number;
  /** Chords per segment for 'chords', an integer in [1, 65536]; default 64. */
  chords?: number;
}

/** A point on the path found by arc distance or by spline parameter. Reused when passed as `out`. */
export interface ArcPoint {
  /** Position, px. */
  x: number;
  y: number;
  /**
   * Direction of travel, rad ∈ (−π, π]: atan2 of the exact tangent; where the tangent is zero (a cusp, a
   * duplicate point, a zero-length segment) the limit from the nearest point where it is not.
   */
  angle: number;
  /** Segment index ∈ [0, segmentCount − 1]. */
  segment: number;
  /** Spline parameter within the segment, ∈ [0, 1]. */
  u: number;
  /** Arc distance from the start of the path, px ∈ [0, length]. */
  distance: number;
  /** The exact tangent dP/du, px per unit u; exactly 0 where the speed is zero to rounding. */
  tx: number;
  ty: number;
}

/** The arc-length parameterisation of a spline: an immutable cumulative length table. */
export interface ArcLength {
  /** Total arc length, px. */
  readonly length: number;
  readonly segmentCount: number;
  readonly method: ArcMethod;
  /**
   * The point at arc distance s px (clamped to [0, length]; NaN counts as 0). Whatever the table's method,
   * the exact methods invert inside a sub-interval by Newton on speedIntegral's bounded Gauss integrals;
   * 'chords' interpolates linearly within its chord, as three.js does. Allocates nothing when `out` is given.
   * Throws a RangeError when there are no segments.
   */
  at(s: number, out?: ArcPoint): ArcPoint;
  /**
   * The point at fraction f ∈ [0, 1] (clamped) of the spline parameter: uniform in segment + u, so equal steps
   * in f are equal steps in parameter, not in distance (the "arc length off" mode). `distance` is its arc
   * distance. Throws a RangeError when there are no segments.
   */
  atParameter(f: number, out?: ArcPoint): ArcPoint;
  /** Arc distance, px, from the start of the path to (segment, u); u ∈ [0, 1] is clamped. */
  distanceAt(segment: number, u: number): number;
}

/**
 * Table nodes per segment for the exact methods. Shorter sub-intervals make the s → u inversion cheaper
 * but the table dearer: on the benchmark's 1,000-point paths, 2 made parameterize 15–35% faster than 4 and
 * at(s) 7–16% slower (interleaved runs in one process), both well inside their targets.
 */
const SUBDIVISIONS = 2;
/** findKinks calls a speed minimum sharp when |P′(m)| < |P″(m)| / SHARP. */
const SHARP = 4;
const DEFAULT_TOLERANCE = 1e-10;
const DEFAULT_CHORDS = 64;
/** Newton stops when the arc-distance residual is below this fraction of the sub-interval's length. */
const NEWTON_TOLERANCE = 1e-12;
const NEWTON_MAX_STEPS = 60;
/** A tangent this small relative to the segment's derivative scale is zero to rounding. */
const ZERO_TANGENT = 1e-9;

/**
 * Builds the arc-length table of a spline: lengths of `SUBDIVISIONS` equal-u sub-intervals per segment (or one
 * per chord), accumulated in one Float64Array across all segments.
 * @throws RangeError for a bad option, or a spline coefficient that is not a finite number.
 */
export function parameterize(spline: Spline, options: ParameterizeOptions = {}): ArcLength {
  const { method = 'gauss', tolerance = DEFAULT_TOLERANCE, chords = DEFAULT_CHORDS } = options;
  if (method !== 'simpson' && method !== 'gauss' && method !== 'chords') {
    throw new RangeError(`Arc-length method must be 'simpson', 'gauss' or 'chords', not ${String(method)}.`);
  }
  if (!(tolerance > 0 && tolerance <= 1e-3)) {
    throw new RangeError(`Arc-length tolerance must be a number in (0, 1e-3], got ${tolerance}.`);
  }
  if (!(Number.isInteger(chords) && chords >= 1 && chords <= 65536)) {
    throw new RangeError(`Chords per segment must be an integer in [1, 65536], got ${chords}.`);
  }
  checkFinite(spline.coefficients, 0, spline.segmentCount - 1);
  const table = new ArcTable(spline, method, tolerance, chords, null);
  table.measure(0, spline.segmentCount - 1);
  return table;
}

/** Throws a RangeError naming the first segment in first … last with a coefficient that is not finite. */
function checkFinite(coefficients: Float64Array, first: number, last: number): void {
  for (let i = first; i <= last; i++) {
    for (let k = 8 * i; k < 8 * i + 8; k++) {
      if (!Number.isFinite(coefficients[k]!)) {
        throw new RangeError(`Segment ${i} has a coefficient that is not a finite number (${coefficients[k]}).`);
      }
    }
  }
}

/**
 * The table of `spline` after segments first … last changed (as `affectedSegments` reports them), reusing every
 * other segment's lengths from `previous` with its method and tolerance; the result equals a full parameterize.
 * The run is s mod segmentCount for s = first … last: 0 ≤ first < segmentCount, last − first < segmentCount
 * (a closed curve's run may wrap), empty when last < first. When the segment count differs, or `previous`
 * was not made by parameterize, it parameterizes in full.
 * @throws RangeError for a run outside those bounds, or a changed segment's coefficient that is not finite.
 */
export function reparameterize(previous: ArcLength, spline: Spline, first: number, last: number): ArcLength {
  if (!(previous instanceof ArcTable)) return parameterize(spline);
  const { method, tolerance, chords } = previous;
  const n = spline.segmentCount;
  if (previous.segmentCount !== n) return parameterize(spline, { method, tolerance, chords });
  const table = new ArcTable(spline, method, tolerance, chords, previous);
  if (last < first) {
    table.measure(0, -1);
    return table;
  }
  if (!(Number.isInteger(first) && Number.isInteger(last) && first >= 0 && first < n && last - first < n)) {
    throw new RangeError(
      `Changed segments must be integers with 0 ≤ first < ${n} and last − first < ${n}, got ${first} … ${last}.`,
    );
  }
  if (last < n) {
    checkFinite(spline.coefficients, first, last);
    table.measure(first, last);
  } else {
    checkFinite(spline.coefficients, first, n - 1);
    checkFinite(spline.coefficients, 0, last - n);
    table.measure(first, n - 1, false);
    table.measure(0, last - n);
  }
  return table;
}

class ArcTable implements ArcLength {
  readonly segmentCount: number;
  length = 0;
  /** Table nodes per segment. */
  readonly per: number;
  /** Length of each sub-interval (per · segmentCount entries), px. */
  readonly lengths: Float64Array;
  /** Arc distance at each node, px; cumulative[0] = 0, cumulative[per · segmentCount] = length. */
  readonly cumulative: Float64Array;
  /** 'simpson' only: each segment's sharp speed minima (2 per segment, NaN-padded; see findKinks). */
  readonly minima: Float64Array;
  /** Exact methods only: each segment's complex zeros of P′ (4 per segment, see speedZeros) for speedIntegral. */
  readonly zeros: Float64Array;
  private readonly coefficients: Float64Array;
  /** The loaded segment's sharp speed minima. */
  private m1 = NaN;
  private m2 = NaN;
  /** The derivative P′(u) = (p2·u + p1)·u + p0 of the loaded segment, per coordinate. */
  private px2 = 0;
  private px1 = 0;
  private px0 = 0;
  private py2 = 0;
  private py1 = 0;
  private py0 = 0;
  private readonly speed: Integrand;

  constructor(
    readonly spline: Spline,
    readonly method: ArcMethod,
    readonly tolerance: number,
    readonly chords: number,
    reuse: { lengths: Float64Array; minima: Float64Array; zeros: Float64Array } | null,
  ) {
    this.segmentCount = spline.segmentCount;
    this.coefficients = spline.coefficients;
    this.per = method === 'chords' ? chords : SUBDIVISIONS;
    const size = this.per * this.segmentCount;
    const minimaSize = method === 'simpson' ? 2 * this.segmentCount : 0;
    const zerosSize = method === 'chords' ? 0 : 4 * this.segmentCount;
    this.lengths = reuse ? new Float64Array(reuse.lengths) : new Float64Array(size);
    this.cumulative = new Float64Array(size + 1);
    this.minima = reuse ? new Float64Array(reuse.minima) : new Float64Array(minimaSize).fill(NaN);
    this.zeros = reuse ? new Float64Array(reuse.zeros) : new Float64Array(zerosSize);
    // One closure per table, reading the loaded segment: the integrators call it monomorphically.
    this.speed = (u: number): number => {
      const dx = (this.px2 * u + this.px1) * u + this.px0;
      const dy = (this.py2 * u + this.py1) * u + this.py0;
      return Math.sqrt(dx * dx + dy * dy);
    };
  }

  /** Measures segments first … last (the others keep their lengths) and re-accumulates the table. */
  measure(first: number, last: number, accumulate = true): void {
    const { per, lengths, cumulative, coefficients: c } = this;
    for (let i = first; i <= last; i++) {
      const o = 8 * i;
      const base = i * per;
      if (this.method === 'chords') {
        let px = c[o + 3]!;
        let py = c[o + 7]!;
        for (let k = 1; k <= per; k++) {
          const u = k / per;
          const x = ((c[o]! * u + c[o + 1]!) * u + c[o + 2]!) * u + c[o + 3]!;
          const y = ((c[o + 4]! * u + c[o + 5]!) * u + c[o + 6]!) * u + c[o + 7]!;
          lengths[base + k - 1] = Math.hypot(x - px, y - py);
          px = x;
          py = y;
        }
        continue;
      }
      speedZeros(c, o, this.zeros, 4 * i);
      if (this.method === 'simpson') {
        this.findKinks(i);
        this.load(i);
      }
      // The Bézier control polygon bounds the arc length from above: the absolute tolerance it gives is
      // the relative tolerance of the segment (or looser by at most the polygon/arc ratio).
      const bx1 = c[o + 2]! / 3;
      const by1 = c[o + 6]! / 3;
      const bx2 = c[o + 1]! / 3 + 2 * bx1;
      const by2 = c[o + 5]! / 3 + 2 * by1;
      const bx3 = c[o]! + c[o + 1]! + c[o + 2]!;
      const by3 = c[o + 4]! + c[o + 5]! + c[o + 6]!;
      const polygon =
        Math.sqrt(bx1 * bx1 + by1 * by1) +
        Math.sqrt((bx2 - bx1) ** 2 + (by2 - by1) ** 2) +
        Math.sqrt((bx3 - bx2) ** 2 + (by3 - by2) ** 2);
      const tol = this.tolerance * polygon;
      if (this.method === 'gauss') {
        speedIntegrals(c, o, this.zeros, 4 * i, 0, 1, per, tol, lengths, base);
      } else {
        for (let k = 0; k < per; k++) lengths[base + k] = this.simpson(k / per, (k + 1) / per, tol / per);
      }
    }
    if (!accumulate) return;
    // Re-accumulating all of it costs one addition per node, nothing next to the integration.
    let sum = 0;
    for (let j = 0; j < lengths.length; j++) {
      sum += lengths[j]!;
      cumulative[j + 1] = sum;
    }
    this.length = sum;
  }

  /**
   * Records segment i's sharp speed minima, where simpson's integrals split. A minimum is sharp when |P′(m)|
   * < |P″(m)| / SHARP: |P′|'s nearest complex singularity, about |P′|/|P″| from m, lies within a quarter of
   * the segment, so a rule may be fooled near it; a kink (|P′| = 0) is the extreme case. A shallow minimum
   * is smooth at that scale and left to the adaptive rule.
   */
  private findKinks(i: number): void {
    const { minima, coefficients: c } = this;
    const o = 8 * i;
    const count = speedMinima(c, o, minima, 2 * i);
    let kept = 0;
    for (let k = 0; k < count; k++) {
      const m = minima[2 * i + k]!;
      const dx = (3 * c[o]! * m + 2 * c[o + 1]!) * m + c[o + 2]!;
      const dy = (3 * c[o + 4]! * m + 2 * c[o + 5]!) * m + c[o + 6]!;
      const ddx = 6 * c[o]! * m + 2 * c[o + 1]!;
      const ddy = 6 * c[o + 4]! * m + 2 * c[o + 5]!;
      if (SHARP * SHARP * (dx * dx + dy * dy) < ddx * ddx + ddy * ddy) minima[2 * i + kept++] = m;
    }
    for (let k = kept; k < 2; k++) minima[2 * i + k] = NaN;
  }

  at(s: number, out: ArcPoint = newArcPoint()): ArcPoint {
    const n = this.lengths.length;
    if (n === 0) throw new RangeError('The path has no segments: it needs more control points.');
    const { cumulative, length, per } = this;
    const d = s > 0 ? (s < length ? s : length) : 0;
    // Largest node j ∈ [0, n − 1] with cumulative[j] ≤ d (skips zero-length sub-intervals forward).
    let lo = 0;
    let hi = n - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (cumulative[mid]! <= d) lo = mid;
      else hi = mid - 1;
    }
    const segment = (lo / per) | 0;
    const k = lo - segment * per;
    const u0 = k / per;
    const u1 = (k + 1) / per;
    const sub = this.lengths[lo]!;
    const r = d - cumulative[lo]!;
    let u: number;
    if (!(sub > 0)) u = d >= length ? u1 : u0;
    else if (this.method === 'chords') u = u0 + (u1 - u0) * Math.min(1, r / sub);
    else u = this.invert(segment, u0, u1, r, sub);
    return this.fill(out, segment, u, d);
  }

  /** The u ∈ [u0, u1] where the arc distance from u0 is r (0 ≤ r ≤ sub): Newton, safeguarded by bisection. */
  private invert(segment: number, u0: number, u1: number, r: number, sub: number): number {
    this.load(segment);
    const tol = this.tolerance * sub;
    const eps = NEWTON_TOLERANCE * sub;
    let lo = u0;
    let hi = u1;
    let u = u0 + (u1 - u0) * (r / sub);
    let f = this.arcBetween(segment, u0, u, tol);
    for (let step = 0; step < NEWTON_MAX_STEPS; step++) {
      const g = f - r;
      if (Math.abs(g) <= eps) break;
      if (g > 0) hi = u;
      else lo = u;
      if (hi - lo <= 4 * Number.EPSILON) break;
      // At zero speed (a cusp) the Newton step is infinite or NaN and fails the bracket test: bisect.
      let next = u - g / this.speed(u);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      // speedIntegral takes as few nodes as the correction's width and its distance from the zeros allow.
      f += this.arcBetween(segment, u, next, tol);
      u = next;
    }
    return u;
  }

  atParameter(f: number, out: ArcPoint = newArcPoint()): ArcPoint {
    const n = this.segmentCount;
    if (n === 0) throw new RangeError('The path has no segments: it needs more control points.');
    const t = (f > 0 ? (f < 1 ? f : 1) : 0) * n;
    const segment = Math.min(n - 1, Math.floor(t));
    const u = t - segment;
    return this.fill(out, segment, u, this.distanceAt(segment, u));
  }

  distanceAt(segment: number, u: number): number {
    if (!(Number.isInteger(segment) && segment >= 0 && segment < this.segmentCount)) {
      throw new RangeError(`Segment index must be an integer in [0, ${this.segmentCount - 1}], got ${segment}.`);
    }
    if (Number.isNaN(u)) throw new RangeError('The spline parameter u must be a number in [0, 1], got NaN.');
    const { per } = this;
    const v = u > 0 ? (u < 1 ? u : 1) : 0;
    const k = Math.min(per - 1, Math.floor(v * per));
    const j = segment * per + k;
    const u0 = k / per;
    const start = this.cumulative[j]!;
    const sub = this.lengths[j]!;
    if (v === u0 || !(sub > 0)) return start;
    if (this.method === 'chords') return start + sub * (v - u0) * per;
    return start + this.arcBetween(segment, u0, v, this.tolerance * sub);
  }

  /** ∫ₐᵇ |P′(u)| du on segment i within `tolerance` (absolute), by the bounded Gauss rule of speedIntegral. */
  private arcBetween(segment: number, a: number, b: number, tolerance: number): number {
    return speedIntegral(this.coefficients, 8 * segment, this.zeros, 4 * segment, a, b, tolerance);
  }

  /**
   * ∫ₐᵇ |P′(u)| du (a < b) on the loaded segment by adaptive Simpson, split at its sharp speed minima so any
   * kink lies on a piece's end; the absolute tolerance is shared among the pieces by width.
   */
  private simpson(a: number, b: number, tolerance: number): number {
    const perWidth = tolerance / (b - a);
    let sum = 0;
    let from = a;
    if (this.m1 > from && this.m1 < b) {
      sum += adaptiveSimpson(this.speed, from, this.m1, perWidth * (this.m1 - from));
      from = this.m1;
    }
    if (this.m2 > from && this.m2 < b) {
      sum += adaptiveSimpson(this.speed, from, this.m2, perWidth * (this.m2 - from));
      from = this.m2;
    }
    return sum + adaptiveSimpson(this.speed, from, b, perWidth * (b - from));
  }

  /** Loads segment i's derivative coefficients (and, for simpson, speed minima) for `speed` and `simpson`. */
  private load(i: number): void {
    const c = this.coefficients;
    const o = 8 * i;
    const simpson = this.minima.length > 0;
    this.m1 = simpson ? this.minima[2 * i]! : NaN;
    this.m2 = simpson ? this.minima[2 * i + 1]! : NaN;
    this.px2 = 3 * c[o]!;
    this.px1 = 2 * c[o + 1]!;
    this.px0 = c[o + 2]!;
    this.py2 = 3 * c[o + 4]!;
    this.py1 = 2 * c[o + 5]!;
    this.py0 = c[o + 6]!;
  }

  private fill(out: ArcPoint, segment: number, u: number, distance: number): ArcPoint {
    const c = this.coefficients;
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
    const scale =
      Math.abs(3 * ax) + Math.abs(2 * bx) + Math.abs(cx) + Math.abs(3 * ay) + Math.abs(2 * by) + Math.abs(cy);
    if (Math.abs(tx) + Math.abs(ty) > ZERO_TANGENT * scale) {
      out.tx = tx;
      out.ty = ty;
      out.angle = Math.atan2(ty, tx);
    } else {
      out.tx = 0;
      out.ty = 0;
      out.angle = this.limitAngle(segment, u);
    }
    out.segment = segment;
    out.u = u;
    out.distance = distance;
    return out;
  }

  /**
   * The direction of travel where P′ vanishes: at a cusp P′(u + h) ≈ P″·h, so the outgoing direction is P″
   * (the incoming −P″ at u = 1); where P″ vanishes too, P′ ≈ 3a·h², direction a. A segment that is a single
   * point takes the nearest neighbouring segment's end direction.
   */
  private limitAngle(segment: number, u: number): number {
    const own = this.segmentLimit(segment, u);
    if (!Number.isNaN(own)) return own;
    for (let step = 1; step < this.segmentCount; step++) {
      const before = segment - step >= 0 ? this.segmentLimit(segment - step, 1) : NaN;
      const after = segment + step < this.segmentCount ? this.segmentLimit(segment + step, 0) : NaN;
      const first = u < 0.5 ? before : after;
      const second = u < 0.5 ? after : before;
      if (!Number.isNaN(first)) return first;
      if (!Number.isNaN(second)) return second;
    }
    return 0;
  }

  /** The direction of travel at (segment, u) from P′, P″ or P‴ in turn; NaN when the segment is a point. */
  private segmentLimit(segment: number, u: number): number {
    const c = this.coefficients;
    const o = 8 * segment;
    const ax = c[o]!;
    const bx = c[o + 1]!;
    const cx = c[o + 2]!;
    const ay = c[o + 4]!;
    const by = c[o + 5]!;
    const cy = c[o + 6]!;
    const scale =
      Math.abs(3 * ax) + Math.abs(2 * bx) + Math.abs(cx) + Math.abs(3 * ay) + Math.abs(2 * by) + Math.abs(cy);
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
}

/** A fresh record for `at` / `atParameter`; allocate one and pass it as `out` on per-frame paths. */
export function newArcPoint(): ArcPoint {
  return { x: 0, y: 0, angle: 0, segment: 0, u: 0, distance: 0, tx: 0, ty: 0 };
}
