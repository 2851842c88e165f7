import { describe, expect, it } from 'vitest';
import { countGaussEvaluations, countSimpsonEvaluations } from '../../src/spline/countSpeedEvaluations';
import { controlPolygonLength } from '../../src/spline/controlPolygonLength';
import { splineFromCoefficients } from '../../src/spline/createSpline';
import { adaptiveSimpson } from '../../src/spline/integrate';
import { speedMinima } from '../../src/spline/speedMinima';
import { expectClose } from '../helpers/close';
import { segmentWithZeros, speed, zerosOf } from '../helpers/complexSegment';
import { derivativeOf, discBound, errorBounds, planPieces, planValue } from '../helpers/gaussBound';

// The evaluation counts on segments with a zero of P′ near [0, 1] (where the Gauss rule needs many nodes and
// bisects) and with speed minima at the edge of "sharp", worked out independently: the Gauss count from the
// reference plan of tests/helpers/gaussBound.ts, the Simpson count by running adaptiveSimpson with a counting
// integrand on the pieces the split rule prescribes. compareArcMethods.test.ts pins them only on a straight
// segment and through the lengths, which stay within tolerance under many wrong counts.

/** Table entries per segment of the exact methods. */
const ENTRIES = 4;

/** Two segments with a zero near [0, 1] and one without, in one spline. */
const NEAR = [
  segmentWithZeros({ re: 60, im: 20 }, { re: 0.4, im: 0.05 }, { re: 3, im: 1 }),
  segmentWithZeros({ re: -90, im: 40 }, { re: 0.62, im: 0.003 }, { re: -0.5, im: 0.2 }),
  segmentWithZeros({ re: 45, im: 45 }, { re: 2, im: -1.5 }, { re: 0.85, im: 0.08 }),
  // Both zeros far: the capped ellipse (ρ = 64) on short intervals, the zeros' own on longer ones.
  segmentWithZeros({ re: 50, im: -30 }, { re: 4, im: 3 }, { re: -3, im: 2.5 }),
];

function joined(segments: readonly Float64Array[]): Float64Array {
  const c = new Float64Array(8 * segments.length);
  segments.forEach((s, i) => {
    c.set(s, 8 * i);
  });
  return c;
}

/** The Gauss evaluations and length by the reference plan: each entry at tolerance · polygon / 4. */
function gaussReference(segments: readonly Float64Array[], tolerance: number): { length: number; evaluations: number } {
  let length = 0;
  let evaluations = 0;
  for (const c of segments) {
    const d = derivativeOf(c);
    const zeros = zerosOf(c);
    const tol = (tolerance * controlPolygonLength(c, 0)) / ENTRIES;
    for (let k = 0; k < ENTRIES; k++) {
      const pieces = planPieces(d, zeros, 0, k / ENTRIES, (k + 1) / ENTRIES, tol);
      evaluations += pieces.reduce((sum, p) => sum + p.n, 0);
      length += planValue(d, pieces);
    }
  }
  return { length, evaluations };
}

describe('countGaussEvaluations on segments with a near zero', () => {
  it('counts the nodes of the reference plan, bisections included', () => {
    const spline = splineFromCoefficients(joined(NEAR));
    for (const tolerance of [1e-3, 1e-6, 1e-9, 1e-12, 0]) {
      const want = gaussReference(NEAR, tolerance);
      const got = countGaussEvaluations(spline, tolerance);
      expect(got.evaluations, `at ${tolerance}`).toBe(want.evaluations);
      expectClose(got.length, want.length, 1e-14, `length at ${tolerance}`);
    }
  });

  it('counts n or n + 1 nodes on an entry at either side of its n-point bound', () => {
    // The first entry [0, ¼] has a rule (for the far segment, on the capped ellipse, ρ = 64); the tolerance is
    // set so that its share tolerance · polygon / 4 sits just above or just below the n-point bound there.
    for (const [c, counts] of [
      [NEAR[0]!, [2, 4, 7]],
      [NEAR[3]!, [1, 2, 3]],
    ] as const) {
      const spline = splineFromCoefficients(c);
      const bounds = errorBounds(derivativeOf(c), zerosOf(c), 0, 0, 0.25);
      const scale = ENTRIES / controlPolygonLength(c, 0);
      for (const n of counts) {
        for (const side of [1 + 1e-9, 1 - 1e-9]) {
          const tolerance = bounds[n - 1]! * side * scale;
          const want = gaussReference([c], tolerance);
          expect(countGaussEvaluations(spline, tolerance).evaluations, `n = ${n}, side ${side}`).toBe(want.evaluations);
        }
        // Not vacuous: the two sides differ by the one node.
        expect(
          countGaussEvaluations(spline, bounds[n - 1]! * (1 - 1e-9) * scale).evaluations -
            countGaussEvaluations(spline, bounds[n - 1]! * (1 + 1e-9) * scale).evaluations,
        ).toBe(1);
      }
    }
  });

  it('counts one node or a bisection on an entry holding a zero, at either side of 2h·M there', () => {
    // A real zero at 0.3 inside the entry [¼, ½] (no rule: ρ = 1); the tolerance is set so that the entry's
    // share sits just above or just below 2h·M on the disc of radius h = ⅛ about its centre.
    const c = segmentWithZeros({ re: 70, im: -40 }, { re: 0.3, im: 0 }, { re: 0.7, im: 0.2 });
    const spline = splineFromCoefficients(c);
    const threshold = 2 * 0.125 * discBound(derivativeOf(c), 0.375, 0.125);
    const scale = ENTRIES / controlPolygonLength(c, 0);
    const counts = [1 + 1e-9, 1 - 1e-9].map((side) => {
      const tolerance = threshold * side * scale;
      const got = countGaussEvaluations(spline, tolerance).evaluations;
      expect(got, `side ${side}`).toBe(gaussReference([c], tolerance).evaluations);
      return got;
    });
    // Not vacuous: one node above, a bisection below.
    expect(counts[1]).toBeGreaterThan(counts[0]!);
  });

  it('a true cusp bisects down to single nodes: the count is the plan’s', () => {
    const cusp = Float64Array.from([0, 4, -4, 1, 8, -12, 6, -1]); // (t², t³), t = 2u − 1
    const spline = splineFromCoefficients(cusp);
    for (const tolerance of [1e-4, 1e-10, 0]) {
      expect(countGaussEvaluations(spline, tolerance).evaluations).toBe(gaussReference([cusp], tolerance).evaluations);
    }
  });
});

/**
 * A segment whose speed has a minimum at u = m: P′(u) = (s + q·t², k·t + r·t²) with t = u − m, so P′(m) = (s, 0)
 * and P″(m) = (0, k) are orthogonal. The minimum is sharp (16|P′|² < |P″|²) when 4s < k.
 */
function withMinimum(m: number, s: number, k: number, q = 1, r = 0.5): Float64Array {
  // Power basis of P′: x′ = q u² − 2qm u + (qm² + s), y′ = r u² + (k − 2rm) u + (rm² − km).
  return Float64Array.from([q / 3, -q * m, q * m * m + s, 5, r / 3, (k - 2 * r * m) / 2, r * m * m - k * m, -3]);
}

/** adaptiveSimpson's evaluations on [a, b] of the segment's speed, at absolute tolerance `tol`. */
function simpsonCalls(c: Float64Array, a: number, b: number, tol: number): number {
  let calls = 0;
  adaptiveSimpson(
    (u) => {
      calls++;
      return speed(c, u);
    },
    a,
    b,
    tol,
  );
  return calls;
}

/** The Simpson count with each entry split at the given points (each inside it), tolerances by width. */
function simpsonReference(c: Float64Array, splits: readonly number[], tolerance: number): number {
  const tol = (tolerance * controlPolygonLength(c, 0)) / ENTRIES;
  let calls = 0;
  for (let k = 0; k < ENTRIES; k++) {
    const a = k / ENTRIES;
    const b = (k + 1) / ENTRIES;
    const cuts = [a, ...splits.filter((m) => m > a && m < b), b];
    for (let j = 0; j + 1 < cuts.length; j++) {
      calls += simpsonCalls(c, cuts[j]!, cuts[j + 1]!, (tol / (b - a)) * (cuts[j + 1]! - cuts[j]!));
    }
  }
  return calls;
}

describe('countSimpsonEvaluations splits at the sharp minima only', () => {
  /** The segment's speed minima as speedMinima finds them (the minimum at m, up to rounding). */
  const minimaOf = (c: Float64Array): number[] => {
    const out = new Float64Array(2);
    const count = speedMinima(c, 0, out, 0);
    return Array.from(out.subarray(0, count));
  };

  it('splits an entry at a minimum just sharp enough, not at one just too blunt', () => {
    for (const m of [0.4, 0.7]) {
      // k = 4: sharp when s < 1. Both in px-sized units (× 100).
      const sharp = withMinimum(m, 0.999, 4).map((v) => 100 * v);
      const blunt = withMinimum(m, 1.001, 4).map((v) => 100 * v);
      for (const c of [sharp, blunt]) {
        const minima = minimaOf(c);
        expect(minima.length).toBe(1);
        expect(minima[0]).toBeCloseTo(m, 12);
      }
      for (const tolerance of [1e-6, 1e-10]) {
        const split = simpsonReference(sharp, minimaOf(sharp), tolerance);
        const whole = simpsonReference(blunt, [], tolerance);
        expect(countSimpsonEvaluations(splineFromCoefficients(sharp), tolerance).evaluations).toBe(split);
        expect(countSimpsonEvaluations(splineFromCoefficients(blunt), tolerance).evaluations).toBe(whole);
        // Not vacuous: the same sharp segment unsplit costs a different count.
        expect(simpsonReference(sharp, [], tolerance)).not.toBe(split);
      }
    }
  });

  it('splits at both of two sharp minima in one entry, in order', () => {
    // P′ = 200(u − z₁)(u − z₂), z₁ = 0.3 + 0.004i, z₂ = 0.45 − 0.006i: the speed dips near both, inside [¼, ½].
    const c = joined([segmentWithZeros({ re: 200, im: 0 }, { re: 0.3, im: 0.004 }, { re: 0.45, im: -0.006 })]);
    const minima = minimaOf(c);
    expect(minima.length).toBe(2);
    for (const m of minima) {
      expect(m).toBeGreaterThan(0.25);
      expect(m).toBeLessThan(0.5);
    }
    for (const tolerance of [1e-6, 1e-10]) {
      const got = countSimpsonEvaluations(splineFromCoefficients(c), tolerance);
      expect(got.evaluations).toBe(simpsonReference(c, minima, tolerance));
    }
  });
});
