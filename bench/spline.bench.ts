import { bench, describe } from 'vitest';
import { createSpline, sampleSpline, type Point } from '../src/spline';
import { seededRandom } from '../tests/helpers/random';

// The same seeded points as bench/arclength.bench.ts.
const random = seededRandom(20260213);
const POINTS: Point[] = Array.from({ length: 1000 }, () => ({ x: random() * 1920, y: random() * 1080 }));
const GRAIN = 64;

// Measures sampleSpline on 1,000 control points at grain 64 (999 segments, 63,937 samples), target
// median ≤ 1 ms. Run with `npm run bench`; this is a benchmark, never a timed test.
describe('spline, 1,000 control points', () => {
  const cardinal = createSpline(POINTS, { kind: 'cardinal' });
  const out = new Float64Array(2 * (cardinal.segmentCount * GRAIN + 1));

  bench('sampleSpline, grain 64, into a reused buffer', () => {
    sampleSpline(cardinal, GRAIN, out);
  });

  bench('sampleSpline, grain 64 (63,937 samples), new array', () => {
    sampleSpline(cardinal, GRAIN);
  });

  // What a fresh 1 MB result costs on its own (allocation + first write of new pages), to read the
  // 'new array' figure against: on a loaded machine this, not the arithmetic, dominates it.
  bench('baseline: allocate and write a Float64Array of that length, no spline', () => {
    new Float64Array(out.length).fill(1);
  });

  bench('createSpline cardinal', () => {
    createSpline(POINTS, { kind: 'cardinal' });
  });

  bench('createSpline b-spline closed', () => {
    createSpline(POINTS, { kind: 'b-spline', closed: true });
  });

  bench('createSpline bezier', () => {
    createSpline(POINTS, { kind: 'bezier' });
  });
});
