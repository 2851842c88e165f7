/**
 * How many times each exact arc-length method evaluates the speed |P′(u)| while measuring a spline: the
 * cost figure of the "Arc-length methods" comparison. The measuring code itself counts nothing (its inner
 * loops stay bare), so these twins follow the same steps with a counter — the same node choice as
 * speedIntegral.ts (the bounded Gauss rule) and the same splits and adaptive rule as simpsonMeasure.ts —
 * and return the length they reach, which equals parameterize's to rounding: tests hold them to it, so a
 * change to the methods that the twins missed fails there.
 */
import { rhoOf, semiMajorSquared } from './bernsteinRho';
import { controlPolygonLength } from './controlPolygonLength';
import { MAX_NODES, NODES, OFFSET, WEIGHTS } from './gaussLegendreRule';
import { adaptiveSimpson } from './integrate';
import { speedMinima } from './speedMinima';
import { speedZeros } from './speedZeros';
import type { Spline } from './types';

/** A measured length and the speed evaluations it took. */
export interface CountedLength {
  /** Arc length, px. */
  readonly length: number;
  /** Evaluations of |P′(u)|. */
  readonly evaluations: number;
}

/** Table entries per segment of the exact methods (GAUSS_MEASURE.entries). */
const ENTRIES = 4;
// speedIntegral.ts's constants: the same values, so the same rule and bisections.
const SEMI_MAJOR_SQUARED_CAP = ((64 + 1 / 64) / 2) ** 2;
const MIN_HALF_WIDTH = 1e-15;
const BOUND_FACTOR = 64 / 15;
/** simpsonMeasure.ts's sharpness of a speed minimum. */
const SHARP = 4;

const zeros = new Float64Array(4);
const minima = new Float64Array(2);

/**
 * The bounded Gauss–Legendre rule of speedIntegral over [a, b] of the segment at `o`, within `tol`
 * (absolute); adds the nodes it evaluates to counter[0].
 */
function gaussCounted(c: Float64Array, o: number, a: number, b: number, tol0: number, counter: number[]): number {
  const p2x = 3 * c[o]!;
  const p1x = 2 * c[o + 1]!;
  const p0x = c[o + 2]!;
  const p2y = 3 * c[o + 4]!;
  const p1y = 2 * c[o + 5]!;
  const p0y = c[o + 6]!;
  const abs2x = Math.abs(p2x);
  const abs2y = Math.abs(p2y);
  const stack: number[] = [a, b, tol0];
  let sum = 0;
  while (stack.length > 0) {
    const tol = stack.pop()!;
    const hi = stack.pop()!;
    const lo = stack.pop()!;
    const mid = (lo + hi) / 2;
    const h = (hi - lo) / 2;
    let e2 = SEMI_MAJOR_SQUARED_CAP;
    const e1 = semiMajorSquared(zeros[0]!, zeros[1]!, mid, h);
    if (e1 < e2) e2 = e1;
    const e3 = semiMajorSquared(zeros[2]!, zeros[3]!, mid, h);
    if (e3 < e2) e2 = e3;
    const rho = rhoOf(e2);
    const d0x = Math.abs((p2x * mid + p1x) * mid + p0x);
    const d0y = Math.abs((p2y * mid + p1y) * mid + p0y);
    const d1x = Math.abs(2 * p2x * mid + p1x);
    const d1y = Math.abs(2 * p2y * mid + p1y);
    let n = 0;
    if (rho > 1) {
      const R = h * Math.sqrt(e2);
      const mx = d0x + (d1x + abs2x * R) * R;
      const my = d0y + (d1y + abs2y * R) * R;
      const shrink = 1 / (rho * rho);
      const hm2 = h * h * (mx * mx + my * my);
      const lead = BOUND_FACTOR / (1 - shrink);
      let bound2 = lead * lead * hm2;
      const floor2 = 16 * Number.EPSILON * Number.EPSILON * hm2;
      for (let k = 1; k <= MAX_NODES; k++) {
        bound2 *= shrink * shrink;
        if (bound2 <= tol * tol || bound2 <= floor2) {
          n = k;
          break;
        }
      }
    }
    if (n === 0) {
      const mx = d0x + (d1x + abs2x * h) * h;
      const my = d0y + (d1y + abs2y * h) * h;
      if (4 * h * h * (mx * mx + my * my) <= tol * tol || h <= MIN_HALF_WIDTH) {
        n = 1;
      } else {
        // The left half is taken next, as in speedIntegral.
        stack.push(mid, hi, tol / 2, lo, mid, tol / 2);
        continue;
      }
    }
    let s = 0;
    for (let j = OFFSET[n]!, end = OFFSET[n + 1]!; j < end; j++) {
      const u = mid + h * NODES[j]!;
      const dx = (p2x * u + p1x) * u + p0x;
      const dy = (p2y * u + p1y) * u + p0y;
      s += WEIGHTS[j]! * Math.sqrt(dx * dx + dy * dy);
    }
    counter[0]! += n;
    sum += s * h;
  }
  return sum;
}

/**
 * The length of `spline` as parameterize's 'gauss' method measures it at relative `tolerance`, and the
 * speed evaluations that takes.
 */
export function countGaussEvaluations(spline: Spline, tolerance: number): CountedLength {
  const c = spline.coefficients;
  const counter = [0];
  let length = 0;
  for (let i = 0; i < spline.segmentCount; i++) {
    const o = 8 * i;
    speedZeros(c, o, zeros, 0);
    const tol = (tolerance * controlPolygonLength(c, o)) / ENTRIES;
    for (let k = 0; k < ENTRIES; k++) {
      const a = k / ENTRIES;
      const b = k === ENTRIES - 1 ? 1 : (k + 1) / ENTRIES;
      length += gaussCounted(c, o, a, b, tol, counter);
    }
  }
  return { length, evaluations: counter[0]! };
}

/**
 * The length of `spline` as parameterize's 'simpson' method measures it at relative `tolerance` (adaptive
 * Simpson on each table entry, split at the sharp speed minima), and the speed evaluations that takes.
 */
export function countSimpsonEvaluations(spline: Spline, tolerance: number): CountedLength {
  const c = spline.coefficients;
  let evaluations = 0;
  let px2 = 0;
  let px1 = 0;
  let px0 = 0;
  let py2 = 0;
  let py1 = 0;
  let py0 = 0;
  const speed = (u: number): number => {
    evaluations++;
    const dx = (px2 * u + px1) * u + px0;
    const dy = (py2 * u + py1) * u + py0;
    return Math.sqrt(dx * dx + dy * dy);
  };
  let length = 0;
  for (let i = 0; i < spline.segmentCount; i++) {
    const o = 8 * i;
    // The sharp minima, as simpsonMeasure's findKinks keeps them.
    const count = speedMinima(c, o, minima, 0);
    let kept = 0;
    for (let k = 0; k < count; k++) {
      const m = minima[k]!;
      const dx = (3 * c[o]! * m + 2 * c[o + 1]!) * m + c[o + 2]!;
      const dy = (3 * c[o + 4]! * m + 2 * c[o + 5]!) * m + c[o + 6]!;
      const ddx = 6 * c[o]! * m + 2 * c[o + 1]!;
      const ddy = 6 * c[o + 4]! * m + 2 * c[o + 5]!;
      if (SHARP * SHARP * (dx * dx + dy * dy) < ddx * ddx + ddy * ddy) minima[kept++] = m;
    }
    for (let k = kept; k < 2; k++) minima[k] = NaN;
    px2 = 3 * c[o]!;
    px1 = 2 * c[o + 1]!;
    px0 = c[o + 2]!;
    py2 = 3 * c[o + 4]!;
    py1 = 2 * c[o + 5]!;
    py0 = c[o + 6]!;
    const tol = (tolerance * controlPolygonLength(c, o)) / ENTRIES;
    for (let k = 0; k < ENTRIES; k++) {
      const a = k / ENTRIES;
      const b = (k + 1) / ENTRIES;
      const perWidth = tol / (b - a);
      let from = a;
      let sum = 0;
      for (const m of minima) {
        if (m > from && m < b) {
          sum += adaptiveSimpson(speed, from, m, perWidth * (m - from));
          from = m;
        }
      }
      length += sum + adaptiveSimpson(speed, from, b, perWidth * (b - from));
    }
  }
  return { length, evaluations };
}
