import { bench, describe } from 'vitest';
import { CatmullRomCurve3, Vector3 } from 'three';
import {
  createSpline,
  newArcPoint,
  parameterize,
  reparameterize,
  sampleEqualDistances,
  type Point,
} from '../src/spline';
import { inversionIntegralCount } from '../src/spline/gaussMeasure';
import { randomWalk } from '../tests/helpers/cubicSpline';
import { seededRandom } from '../tests/helpers/random';
import {
  checksum,
  compareWithThree,
  formatComparison,
  keep,
  medianMs,
  randomFractions,
  referenceLength,
} from './compare-three';

// Measures parameterize on 1,000 control points (target: median ≤ 1 ms), at(s) (median ≤ 1 µs), simpson
// against gauss, and the three.js CatmullRomCurve3 comparison. The figures below are printed once, before the
// Vitest bench table; `npm run bench` shows both. This is a benchmark, never a timed test.

/** The same 1,000 seeded screen points as bench/spline.bench.ts: a wild curve with loops and near-cusps. */
const random = seededRandom(20260213);
const SCREEN: Point[] = Array.from({ length: 1000 }, () => ({ x: random() * 1920, y: random() * 1080 }));
/** A drawn-looking path: a seeded random walk of 1,000 points, steps 20–120 px. */
const WALK: Point[] = randomWalk(1000, 7);

function simpsonVersusGauss(points: readonly Point[], label: string): string {
  const spline = createSpline(points, { kind: 'cardinal' });
  const reference = referenceLength(spline, 256);
  const lines = [`simpson vs gauss (${label}, 1,000 points, cardinal): median build time and length error`];
  for (const tolerance of [1e-6, 1e-8, 1e-10]) {
    for (const method of ['simpson', 'gauss'] as const) {
      const error = Math.abs(parameterize(spline, { method, tolerance }).length - reference) / reference;
      const ms = medianMs(() => parameterize(spline, { method, tolerance }), 21, 5);
      lines.push(
        `  tolerance ${tolerance.toExponential(0)} ${method.padEnd(7)} ${ms.toFixed(3)} ms, relative error ${error.toExponential(2)}`,
      );
    }
  }
  return lines.join('\n');
}

/** three.js's default getSpacedPoints table (200 chords for the whole curve): its length error. */
/** Mean integrals per at(s) call over the comparison's random fractions: the inversion's cost (gaussMeasure.ts). */
function integralsPerCall(points: readonly Point[], label: string): string {
  const arc = parameterize(createSpline(points, { kind: 'cardinal' }));
  const out = newArcPoint();
  const fractions = randomFractions(20_000, 20261216);
  const before = inversionIntegralCount();
  for (const f of fractions) arc.at(f * arc.length, out);
  const perCall = (inversionIntegralCount() - before) / fractions.length;
  return `at(s) on ${label}: ${perCall.toFixed(3)} integrals per call (mean; the rest Taylor steps)`;
}

function threeDefaultError(points: readonly Point[]): string {
  const spline = createSpline(points, { kind: 'cardinal' });
  const reference = referenceLength(spline, 256);
  const curve = new CatmullRomCurve3(
    points.map((p) => new Vector3(p.x, p.y, 0)),
    false,
    'catmullrom',
    0.5,
  );
  return `three.js default 200-chord table on ${points.length} points: relative length error ${(
    Math.abs(curve.getLength() - reference) / reference
  ).toExponential(2)}`;
}

console.log(
  [
    formatComparison(compareWithThree(SCREEN), 'seeded screen points'),
    formatComparison(compareWithThree(WALK), 'seeded random walk'),
    integralsPerCall(SCREEN, 'screen points'),
    integralsPerCall(WALK, 'random walk'),
    simpsonVersusGauss(SCREEN, 'screen points'),
    simpsonVersusGauss(WALK, 'random walk'),
    threeDefaultError(WALK.slice(0, 50)),
    threeDefaultError(WALK),
    `(sum of the timed points' x, kept so that no call is optimised away: ${checksum.toExponential(6)})`,
  ].join('\n'),
);

describe('arc length, 1,000 control points (cardinal)', () => {
  const screen = createSpline(SCREEN, { kind: 'cardinal' });
  const walk = createSpline(WALK, { kind: 'cardinal' });
  const arc = parameterize(screen);
  const out = newArcPoint();
  const CALLS = 1000;
  // Seeded random fractions read from an array, as in the comparison above: no per-call arithmetic timed. The
  // x coordinates are summed into the checksum, which outlives the benches, so that no call is optimised away.
  const fractions = randomFractions(CALLS, 20261216);

  bench('parameterize gauss (default), screen points', () => {
    parameterize(screen, { method: 'gauss' });
  });
  bench('parameterize simpson, screen points', () => {
    parameterize(screen, { method: 'simpson' });
  });
  bench('parameterize gauss, random walk', () => {
    parameterize(walk, { method: 'gauss' });
  });
  bench('parameterize chords (64 per segment), screen points', () => {
    parameterize(screen, { method: 'chords' });
  });
  bench('reparameterize 4 segments after a point moved', () => {
    reparameterize(arc, screen, 500, 503);
  });
  bench(`at(s) × ${CALLS} (divide the time by ${CALLS} for one call)`, () => {
    const { length } = arc;
    let x = 0;
    for (let k = 0; k < CALLS; k++) x += arc.at(fractions[k]! * length, out).x;
    keep(x);
  });
  // The markers of 1,000 points at density 4: 3,997 points at equal arc length, by one sweep and by at(s).
  const MARKERS = 4 * screen.segmentCount + 1;
  const markerBuffer = new Float64Array(2 * MARKERS);
  bench(`sampleEqualDistances, ${MARKERS} markers (one sweep)`, () => {
    sampleEqualDistances(arc, arc.length / (MARKERS - 1), MARKERS, markerBuffer, true);
  });
  bench(`at(k·L/M) for the same ${MARKERS} markers`, () => {
    const step = arc.length / (MARKERS - 1);
    for (let k = 0; k < MARKERS; k++) {
      arc.at(k * step, out);
      markerBuffer[2 * k] = out.x;
      markerBuffer[2 * k + 1] = out.y;
    }
  });
  bench(`atParameter(f) × ${CALLS}`, () => {
    let x = 0;
    for (let k = 0; k < CALLS; k++) x += arc.atParameter(fractions[k]!, out).x;
    keep(x);
  });
});
