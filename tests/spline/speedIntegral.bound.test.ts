import { describe, expect, it } from 'vitest';
import { fewestGaussNodes, speedIntegral, speedIntegrals } from '../../src/spline/speedIntegral';
import { expectClose } from '../helpers/close';
import { segmentWithZeros, speed, zerosOf } from '../helpers/complexSegment';
import { derivativeOf, discBound, errorBounds, gaussSum, planPieces, planValue } from '../helpers/gaussBound';

// The node counts and bisections the proven bound prescribes, pinned against tests/helpers/gaussBound.ts (an
// independent working of the same bound) and against hand-worked values: the property tests of
// speedIntegral.test.ts only ask for results within tolerance, which the bound's slack lets many wrong node
// counts meet.

/** Segments with P′ = A(u − z₁)(u − z₂): a zero near [0, 1] (so Gauss converges slowly), the other apart. */
const SEGMENTS = [
  segmentWithZeros({ re: 60, im: 20 }, { re: 0.4, im: 0.05 }, { re: 3, im: 1 }),
  segmentWithZeros({ re: -90, im: 40 }, { re: 0.62, im: 0.003 }, { re: -0.5, im: 0.2 }),
  segmentWithZeros({ re: 30, im: -70 }, { re: 0.3, im: 0.4 }, { re: 0.8, im: -0.1 }),
];

/** Relative agreement of two sums by the same rule (rounding apart); another node count differs by more. */
const SAME_RULE = 4e-15;

describe('fewestGaussNodes, worked by hand', () => {
  // hm2 = 1, ρ = 2: the bound is (64/15)/(1 − ¼)·4⁻ⁿ = (256/45)·4⁻ⁿ.
  const bound = (n: number): number => (256 / 45) * 4 ** -n;

  it('gives the first n whose bound is within the tolerance, at either side of each bound', () => {
    for (const n of [1, 2, 5, 13]) {
      expect(fewestGaussNodes(1, 2, bound(n) * (1 + 1e-12))).toBe(n);
      expect(fewestGaussNodes(1, 2, bound(n) * (1 - 1e-12))).toBe(n + 1);
    }
    // The bound scales with h·M = √hm2: hm2 = 1e6 needs a tolerance 1e3 times looser for the same n.
    expect(fewestGaussNodes(1e6, 2, 1e3 * bound(3) * (1 + 1e-12))).toBe(3);
    expect(fewestGaussNodes(1e6, 2, 1e3 * bound(3) * (1 - 1e-12))).toBe(4);
  });

  it('gives up to 24 nodes, and 0 when 24 do not meet the tolerance', () => {
    expect(fewestGaussNodes(1, 2, bound(24) * (1 + 1e-12))).toBe(24);
    expect(fewestGaussNodes(1, 2, bound(24) * (1 - 1e-12))).toBe(0);
    // ρ = 1 (a zero on the interval): no rule at all.
    expect(fewestGaussNodes(1, 1, 1)).toBe(0);
  });

  it('stops at the rounding floor 4ε·h·M whatever the tolerance, relative to h·M', () => {
    // ρ = 8: the bound is (64/15)/(63/64)·64⁻ⁿ, 1.5e-14·h·M at n = 8 and 2.4e-16·h·M at n = 9, under 4ε·h·M.
    for (const hm2 of [1, 1e20, 1e-20]) {
      expect(fewestGaussNodes(hm2, 8, 0)).toBe(9);
      expect(fewestGaussNodes(hm2, 8, 1e-300)).toBe(9);
    }
    // A tolerance looser than the floor still decides: 1e-10·h·M needs n = 6 (bound 6.3e-11 at n = 6).
    expect(fewestGaussNodes(1e20, 8, 1e-10 * 1e10)).toBe(6);
    // M = 0 (a point): one node, even at tolerance 0.
    expect(fewestGaussNodes(0, 8, 0)).toBe(1);
  });
});

describe('speedIntegral follows the bound exactly', () => {
  it('integrates an interval the bound accepts whole with exactly the n-point rule, at either side of the bound', () => {
    for (const c of SEGMENTS) {
      const zeros = zerosOf(c);
      const d = derivativeOf(c);
      for (const [a, b] of [
        [0, 0.25],
        [0.5, 0.75],
        [0.1, 0.3],
      ] as const) {
        const bounds = errorBounds(d, zeros, 0, a, b);
        for (const n of [2, 4]) {
          const at = speedIntegral(c, 0, zeros, 0, a, b, bounds[n - 1]! * (1 + 1e-9));
          const below = speedIntegral(c, 0, zeros, 0, a, b, bounds[n - 1]! * (1 - 1e-9));
          expectClose(at, gaussSum(d, a, b, n), SAME_RULE, `${n} nodes on [${a}, ${b}]`);
          expectClose(below, gaussSum(d, a, b, n + 1), SAME_RULE, `${n + 1} nodes on [${a}, ${b}]`);
          // Not vacuous: n and n + 1 nodes give different numbers here.
          expect(Math.abs(at - below)).toBeGreaterThan(4 * SAME_RULE * at);
        }
      }
    }
  });

  it('bisects where the bound accepts no rule, each half at half the tolerance: the reference plan’s sum', () => {
    let bisected = 0;
    for (const c of SEGMENTS) {
      const zeros = zerosOf(c);
      const d = derivativeOf(c);
      for (const [a, b] of [
        [0, 1],
        [0.25, 0.5],
        [0.5, 0.75],
        [0.2, 0.9],
      ] as const) {
        for (const tolerance of [1e-2, 1e-5, 1e-8, 1e-11]) {
          const pieces = planPieces(d, zeros, 0, a, b, tolerance);
          if (pieces.length > 1) bisected++;
          const got = speedIntegral(c, 0, zeros, 0, a, b, tolerance);
          expectClose(got, planValue(d, pieces), SAME_RULE, `[${a}, ${b}] at ${tolerance}`);
        }
      }
    }
    expect(bisected).toBeGreaterThan(20);
  });

  it('accepts one node on a tiny interval at a cusp once 2h·M is within the tolerance, else bisects to 1e-15', () => {
    // (t², t³), t = 2u − 1: P′ vanishes at u = ½, so no interval about ½ has a rule (ρ = 1); on [½ − h, ½ + h]
    // the disc bound at radius h is M = (|P″(½)| + |p₂|·h)·h per coordinate, and 2h·M ≤ tol decides between
    // one node and a bisection.
    const cusp = Float64Array.from([0, 4, -4, 1, 8, -12, 6, -1]);
    const zeros = zerosOf(cusp);
    const d = derivativeOf(cusp);
    for (const [h, tolerance] of [
      [1e-6, 1e-9],
      [1e-6, 1e-11],
      [1e-3, 1e-5],
      [0.25, 1e-7],
      [1e-9, 0],
    ] as const) {
      const pieces = planPieces(d, zeros, 0, 0.5 - h, 0.5 + h, tolerance);
      const got = speedIntegral(cusp, 0, zeros, 0, 0.5 - h, 0.5 + h, tolerance);
      expectClose(got, planValue(d, pieces), SAME_RULE, `h = ${h} at ${tolerance}`);
    }
    // By hand, on [½ − h, ½ + h] with h = 1e-6: P′ = (8u − 4, 24u² − 24u + 6), so at ½ P′ = 0, P″ = (8, 0) and
    // p₂ = (0, 24): M = hypot(8h, 24h²) and 2h·M ≈ 1.6e-11.
    const h = 1e-6;
    const m = Math.hypot(8 * h, 24 * h * h);
    expect(2 * h * m).toBeGreaterThan(1e-11);
    expect(2 * h * m).toBeLessThan(1e-10);
    // Within 1e-10: one node, at the cusp itself, where the speed is 0.
    expect(speedIntegral(cusp, 0, zeros, 0, 0.5 - h, 0.5 + h, 1e-10)).toBe(0);
    // Not within 1e-11: bisected into halves that do not have the cusp at a node.
    expect(speedIntegral(cusp, 0, zeros, 0, 0.5 - h, 0.5 + h, 1e-11)).toBeGreaterThan(0);
  });

  it('speedIntegrals gives each part its own plan at tolerance / parts', () => {
    for (const c of SEGMENTS) {
      const zeros = zerosOf(c);
      const d = derivativeOf(c);
      for (const parts of [1, 3, 4]) {
        const out = new Float64Array(parts);
        speedIntegrals(c, 0, zeros, 0, 0.1, 0.9, parts, 1e-6, out, 0);
        for (let k = 0; k < parts; k++) {
          const a = 0.1 + k * (0.8 / parts);
          const b = k === parts - 1 ? 0.9 : 0.1 + (k + 1) * (0.8 / parts);
          expectClose(out[k]!, planValue(d, planPieces(d, zeros, 0, a, b, 1e-6 / parts)), SAME_RULE, `part ${k}`);
        }
      }
    }
  });
});

describe('speedIntegral at a zero of P′ inside the interval (no rule: one node or a bisection)', () => {
  it('takes one node exactly when 2h·M on the disc of radius h is within the tolerance', () => {
    // A real zero at 0.3 (ρ = 1 on any interval holding it) and a complex one: P′, P″ and p₂ are non-zero in
    // both coordinates at the interval's centre, which is off the zero.
    const c = segmentWithZeros({ re: 70, im: -40 }, { re: 0.3, im: 0 }, { re: 0.7, im: 0.2 });
    const zeros = zerosOf(c);
    const d = derivativeOf(c);
    for (const h of [1e-3, 1e-5]) {
      const [a, b] = [0.3 - 0.6 * h, 0.3 + 1.4 * h];
      const threshold = 2 * h * discBound(d, (a + b) / 2, h);
      const midpoint = 2 * h * speed(c, (a + b) / 2);
      expectClose(
        speedIntegral(c, 0, zeros, 0, a, b, threshold * (1 + 1e-9)),
        midpoint,
        SAME_RULE,
        `one node, h = ${h}`,
      );
      const pieces = planPieces(d, zeros, 0, a, b, threshold * (1 - 1e-9));
      expect(pieces.length).toBeGreaterThan(1);
      const bisected = speedIntegral(c, 0, zeros, 0, a, b, threshold * (1 - 1e-9));
      expectClose(bisected, planValue(d, pieces), SAME_RULE, `bisected, h = ${h}`);
      expect(Math.abs(bisected - midpoint)).toBeGreaterThan(1e-9 * midpoint);
    }
  });
});

describe('speedIntegrals’ parts', () => {
  it('ends the last part at b itself, not at a + parts·width (which rounding can move)', () => {
    const c = SEGMENTS[0]!;
    const zeros = zerosOf(c);
    const [a, b, parts] = [0.2, 0.9, 3];
    const width = (b - a) / parts;
    expect(a + parts * width).not.toBe(b);
    const out = new Float64Array(parts);
    speedIntegrals(c, 0, zeros, 0, a, b, parts, 1e-6, out, 0);
    // The same computation as a one-part call on the last piece: equal to the last bit.
    expect(out[parts - 1]).toBe(speedIntegral(c, 0, zeros, 0, a + (parts - 1) * width, b, 1e-6 / parts));
  });

  it('fills exactly its parts with NaN for a coefficient that is not finite', () => {
    const bad = Float64Array.from([1, NaN, 0, 0, 0, 1, 0, 0]);
    const out = new Float64Array(5).fill(-1);
    speedIntegrals(bad, 0, zerosOf(bad), 0, 0, 1, 3, 1e-10, out, 1);
    expect(Array.from(out)).toEqual([-1, NaN, NaN, NaN, -1]);
  });

  it('counts a derivative whose coefficients sum past the double range as not finite (NaN, no endless bisection)', () => {
    // Each coefficient of P′ is 0.35e308, finite; their sum overflows. Integrating would meet no bound (M is
    // infinite), so the check of the sum returns NaN at once.
    const huge = 0.35e308;
    const c = Float64Array.from([huge / 3, huge / 2, huge, 0, huge / 3, huge / 2, huge, 0]);
    expect(speedIntegral(c, 0, new Float64Array([NaN, NaN, NaN, NaN]), 0, 0, 1, 1e-10)).toBeNaN();
  });
});

describe('speedIntegral’s messages', () => {
  const good = Float64Array.from([1, 0, 1, 0, 0, 1, 0, 0]);
  const zeros = zerosOf(good);

  it('names the limits, the tolerance and the parts it refuses', () => {
    expect(() => speedIntegral(good, 0, zeros, 0, NaN, 1, 1e-10)).toThrow(
      'Integration limits must be finite numbers with a ≤ b, got NaN and 1.',
    );
    expect(() => speedIntegral(good, 0, zeros, 0, 0, 1, -1)).toThrow('The tolerance must be a number ≥ 0, got -1.');
    expect(() => {
      speedIntegrals(good, 0, zeros, 0, 0, 1, 2.5, 1e-10, new Float64Array(3), 0);
    }).toThrow('The number of parts must be a positive integer, got 2.5.');
  });
});
