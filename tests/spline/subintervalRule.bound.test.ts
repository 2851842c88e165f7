import { describe, expect, it } from 'vitest';
import { subintervalNodes } from '../../src/spline/subintervalRule';
import { segmentWithZeros, zerosOf } from '../helpers/complexSegment';
import { derivativeOf, errorBounds, nodesFor } from '../helpers/gaussBound';

// The node count of an entry is the bound's, pinned against tests/helpers/gaussBound.ts (an independent
// working of speedIntegral's bound): subintervalRule.test.ts only asks that the chosen rule meets the
// tolerance, which the bound's slack lets many wrong counts do.

/** P′ = A(u − z₁)(u − z₂) with both coordinates of P′, P″ and p₂ non-zero, a zero near each entry in turn. */
const SEGMENTS = [
  segmentWithZeros({ re: 60, im: 20 }, { re: 0.4, im: 0.05 }, { re: 3, im: 1 }),
  segmentWithZeros({ re: -90, im: 40 }, { re: 0.62, im: 0.003 }, { re: -0.5, im: 0.2 }),
  segmentWithZeros({ re: 30, im: -70 }, { re: 0.3, im: 0.4 }, { re: 0.8, im: -0.1 }),
  // The near zero in the second slot of the zeros array.
  segmentWithZeros({ re: 45, im: 45 }, { re: 2, im: -1.5 }, { re: 0.85, im: 0.08 }),
  // Both zeros far: the capped ellipse (ρ = 64) on short intervals, the zeros' own on longer ones.
  segmentWithZeros({ re: 50, im: -30 }, { re: 4, im: 3 }, { re: -3, im: 2.5 }),
];
const ENTRIES = [
  [0, 0.25],
  [0.25, 0.5],
  [0.5, 0.75],
  [0.75, 1],
  [0.3, 0.45],
] as const;

describe('subintervalNodes pins the bound’s node count', () => {
  it('gives the first n whose bound meets the tolerance, at either side of that bound', () => {
    let pinned = 0;
    for (const c of SEGMENTS) {
      const zeros = zerosOf(c);
      const d = derivativeOf(c);
      for (const [u0, u1] of ENTRIES) {
        const bounds = errorBounds(d, zeros, 0, u0, u1);
        for (const n of [1, 3, 7, 12, 20]) {
          const bound = bounds[n - 1]!;
          // Where the rounding floor decides, the tolerance does not: skip those counts.
          if (nodesFor(d, zeros, 0, u0, u1, bound * (1 - 1e-9)) !== n + 1) continue;
          pinned++;
          expect(subintervalNodes(c, 0, zeros, 0, u0, u1, bound * (1 + 1e-9)), `${n} on [${u0}, ${u1}]`).toBe(n);
          expect(subintervalNodes(c, 0, zeros, 0, u0, u1, bound * (1 - 1e-9)), `${n + 1} on [${u0}, ${u1}]`).toBe(
            n + 1,
          );
        }
      }
    }
    expect(pinned).toBeGreaterThan(60);
  });

  it('is the reference count at round tolerances, 0 where 24 nodes do not suffice', () => {
    let none = 0;
    for (const c of SEGMENTS) {
      const zeros = zerosOf(c);
      const d = derivativeOf(c);
      for (const [u0, u1] of [...ENTRIES, [0, 1] as const]) {
        for (const tolerance of [1e-2, 1e-6, 1e-10, 0]) {
          const want = nodesFor(d, zeros, 0, u0, u1, tolerance);
          if (want === 0) none++;
          expect(subintervalNodes(c, 0, zeros, 0, u0, u1, tolerance), `[${u0}, ${u1}] at ${tolerance}`).toBe(want);
        }
      }
    }
    expect(none).toBeGreaterThan(3);
  });

  it('takes the zeros from their offset in the array', () => {
    const c = SEGMENTS[1]!;
    const zeros = zerosOf(c);
    const padded = Float64Array.from([9, 9, 9, ...zeros]);
    for (const tolerance of [1e-3, 1e-9]) {
      expect(subintervalNodes(c, 0, padded, 3, 0.5, 0.75, tolerance)).toBe(
        subintervalNodes(c, 0, zeros, 0, 0.5, 0.75, tolerance),
      );
    }
  });
});
