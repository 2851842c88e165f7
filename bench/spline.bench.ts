import { bench, describe } from 'vitest';
import { createSpline, parameterize, sampleSpline, type Point, type SplineOptions } from '../src/spline';
import { seededRandom } from '../tests/helpers/random';
import { medianMs } from './compare-three';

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

// The newer kinds on the same 1,000 points: createSpline (target median ≤ 0.2 ms) and parameterize (gauss,
// default; target median ≤ 1 ms). The medians (101 runs after 100 warm-up runs) are printed before the table.
const NEW_KINDS: readonly (readonly [string, SplineOptions])[] = [
  ['catmull-rom α = 0.5', { kind: 'catmull-rom', alpha: 0.5 }],
  ['catmull-rom α = 1', { kind: 'catmull-rom', alpha: 1 }],
  [
    'kochanek-bartels T 0.2 C −0.3 B 0.4',
    { kind: 'kochanek-bartels', kb: { tension: 0.2, continuity: -0.3, bias: 0.4 } },
  ],
  ['natural', { kind: 'natural' }],
  ['natural closed', { kind: 'natural', closed: true }],
];
// Warm every kind's code up first, so the first kind measured does not pay for the compiler.
for (let k = 0; k < 200; k++) for (const [, options] of NEW_KINDS) createSpline(POINTS, options);
console.log(
  [
    'newer kinds, 1,000 points: median createSpline / parameterize (gauss)',
    ...NEW_KINDS.map(([label, options]) => {
      const build = medianMs(() => createSpline(POINTS, options), 101, 100);
      const spline = createSpline(POINTS, options);
      const measure = medianMs(() => parameterize(spline, { method: 'gauss' }), 101, 100);
      return `  ${label.padEnd(38)} ${build.toFixed(3)} ms / ${measure.toFixed(3)} ms`;
    }),
  ].join('\n'),
);

describe('newer curve kinds, 1,000 control points', () => {
  for (const [label, options] of NEW_KINDS) {
    const spline = createSpline(POINTS, options);
    bench(`createSpline ${label}`, () => {
      createSpline(POINTS, options);
    });
    bench(`parameterize ${label}`, () => {
      parameterize(spline, { method: 'gauss' });
    });
  }
});
