import { CatmullRomCurve3, Vector3 } from 'three';
import { createSpline, parameterize, newArcPoint, type ArcMethod, type Point, type Spline } from '../src/spline';
import { seededRandom } from '../tests/helpers/random';
import { compositeGauss, speedOf } from '../tests/helpers/reference';

/**
 * The peer comparison printed by bench/arclength.bench.ts: our parameterize against three.js's
 * CatmullRomCurve3 length table on the same points.
 *
 * Fairness: three's open CatmullRomCurve3 extrapolates its end points as 2P₀ − P₁ and 2Pₙ₋₁ − Pₙ₋₂ and its
 * 'catmullrom' type with tension 0.5 uses the tangent 0.5·(Pᵢ₊₁ − Pᵢ₋₁) — exactly our cardinal τ = 0.5 with
 * 'reflect' ends, and its t maps uniformly onto the n − 1 segments like our segment + u. So passing the same
 * points (z = 0) gives the same curve; `curveMismatch` measures that. Each side builds its table from
 * scratch: ours from the spline's coefficients (createSpline is not timed, like three's constructor), three's
 * updateArcLengths() (needsUpdate, then getLengths()), with arcLengthDivisions = 64 per segment.
 */
export interface ThreeComparison {
  points: number;
  segments: number;
  divisions: number;
  /** Largest |ours − three| over sampled parameters, px: 0 up to rounding when the curves are the same. */
  curveMismatch: number;
  referenceLength: number;
  /** |reference(256 panels) − reference(128 panels)|: how far the reference itself can be trusted, px. */
  referenceUncertainty: number;
  oursMs: number;
  threeMs: number;
  oursError: number;
  threeError: number;
  /** Median µs per call of at(s) and of three's getPointAt(u). */
  oursAtUs: number;
  threeAtUs: number;
}

function median(values: number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[sorted.length >> 1]!;
}

/** Calls per timed run of at(s) and getPointAt, and the seeded random fractions of the length they look up. */
const AT_CALLS = 20_000;
const AT_FRACTIONS = randomFractions(AT_CALLS, 20261216);

/** `count` seeded random numbers in [0, 1): the arc-length fractions every point-at-distance bench looks up. */
export function randomFractions(count: number, seed: number): Float64Array {
  const random = seededRandom(seed);
  return Float64Array.from({ length: count }, () => random());
}

/** What the timed loops sum, kept so that their calls are not optimised away; `npm run bench` prints it. */
export let checksum = 0;

/** Adds a timed loop's sum to the checksum. */
export function keep(sum: number): void {
  checksum += sum;
}

/**
 * Median wall time of each of `fns` over `runs` runs, ms, after `warmup` runs of each: the runs alternate
 * between them, so that a change of the machine's speed during the measurement reaches all of them alike.
 */
export function alternatingMedians(fns: readonly (() => void)[], runs = 41, warmup = 10): number[] {
  for (let k = 0; k < warmup; k++) for (const fn of fns) fn();
  const times = fns.map((): number[] => []);
  for (let k = 0; k < runs; k++) {
    fns.forEach((fn, i) => {
      const t0 = performance.now();
      fn();
      times[i]!.push(performance.now() - t0);
    });
  }
  return times.map(median);
}

/** Median wall time of fn over `runs` runs after `warmup` runs, ms. */
export function medianMs(fn: () => void, runs = 41, warmup = 10): number {
  for (let k = 0; k < warmup; k++) fn();
  const times: number[] = [];
  for (let k = 0; k < runs; k++) {
    const t0 = performance.now();
    fn();
    times.push(performance.now() - t0);
  }
  return median(times);
}

/** High-precision length: composite 20-point Gauss–Legendre on every segment (independent of src/). */
export function referenceLength(spline: Spline, panels: number): number {
  let sum = 0;
  for (let i = 0; i < spline.segmentCount; i++) sum += compositeGauss(speedOf(spline, i), 0, 1, panels);
  return sum;
}

export function compareWithThree(points: readonly Point[], method: ArcMethod = 'gauss'): ThreeComparison {
  const spline = createSpline(points, { kind: 'cardinal', tension: 0.5, ends: 'reflect' });
  const segments = spline.segmentCount;
  const divisions = 64 * segments;
  const curve = new CatmullRomCurve3(
    points.map((p) => new Vector3(p.x, p.y, 0)),
    false,
    'catmullrom',
    0.5,
  );
  curve.arcLengthDivisions = divisions;

  let curveMismatch = 0;
  const v = new Vector3();
  for (let k = 0; k <= 10_000; k++) {
    const t = k / 10_000;
    const tau = t * segments;
    const segment = Math.min(segments - 1, Math.floor(tau));
    const ours = spline.point(segment, tau - segment);
    curve.getPoint(t, v);
    curveMismatch = Math.max(curveMismatch, Math.hypot(ours.x - v.x, ours.y - v.y));
  }

  const fine = referenceLength(spline, 256);
  const coarse = referenceLength(spline, 128);
  const oursLength = parameterize(spline, { method }).length;
  curve.updateArcLengths();
  const threeLength = curve.getLength();

  // Both warm up until the JIT has settled (100 and 20 runs, under 0.3 s each), then take the median of many runs.
  const oursMs = medianMs(() => parameterize(spline, { method }), 101, 100);
  // updateArcLengths() = needsUpdate = true, then getLengths(): the table rebuilt from scratch.
  const threeMs = medianMs(
    () => {
      curve.updateArcLengths();
    },
    31,
    20,
  );

  const arc = parameterize(spline, { method });
  const out = newArcPoint();
  const { length } = arc;
  // Both look up the same seeded random fractions of the length (three's getPointAt takes the fraction u),
  // read from an array so that no per-call arithmetic (a floating-point modulo, a boxed counter) is timed,
  // and sum one coordinate so that the calls cannot be optimised away; the runs alternate between the two.
  const [oursAtUs, threeAtUs] = alternatingMedians(
    [
      () => {
        let sum = 0;
        for (let k = 0; k < AT_CALLS; k++) sum += arc.at(AT_FRACTIONS[k]! * length, out).x;
        checksum += sum;
      },
      () => {
        let sum = 0;
        for (let k = 0; k < AT_CALLS; k++) sum += curve.getPointAt(AT_FRACTIONS[k]!, v).x;
        checksum += sum;
      },
    ],
    21,
    3,
  ).map((ms) => (1000 * ms) / AT_CALLS) as [number, number];

  return {
    points: points.length,
    segments,
    divisions,
    curveMismatch,
    referenceLength: fine,
    referenceUncertainty: Math.abs(fine - coarse),
    oursMs,
    threeMs,
    oursError: Math.abs(oursLength - fine),
    threeError: Math.abs(threeLength - fine),
    oursAtUs,
    threeAtUs,
  };
}

/** The comparison as the lines `npm run bench` prints. */
export function formatComparison(c: ThreeComparison, label: string): string {
  const rel = (e: number): string => (e / c.referenceLength).toExponential(2);
  return [
    `three.js comparison (${label}): ${c.points} points, ${c.segments} segments, three arcLengthDivisions = ${c.divisions}`,
    `  same curve: max |ours − three| over 10,001 parameters = ${c.curveMismatch.toExponential(2)} px`,
    `  reference length ${c.referenceLength.toFixed(6)} px (composite 20-pt Gauss, 256 panels/segment; ` +
      `change from 128 panels ${c.referenceUncertainty.toExponential(2)} px)`,
    `  build table: ours ${c.oursMs.toFixed(3)} ms, three ${c.threeMs.toFixed(3)} ms (median): ` +
      `ours ${(c.threeMs / c.oursMs).toFixed(1)}× faster`,
    `  length error: ours ${c.oursError.toExponential(2)} px (${rel(c.oursError)}), ` +
      `three ${c.threeError.toExponential(2)} px (${rel(c.threeError)})`,
    `  point at distance: ours at(s) ${c.oursAtUs.toFixed(3)} µs, three getPointAt ${c.threeAtUs.toFixed(3)} µs (median per call)`,
  ].join('\n');
}
