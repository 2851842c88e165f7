import { describe, expect, it } from 'vitest';
import { SPLINE_KINDS, type SplineKind } from '../../src/spline';
import { basisMatrix, blendingWeights, FIXED_MATRIX_KINDS, hasFixedMatrix } from '../../src/spline/basisMatrix';
import { expectClose } from '../helpers/close';

/** The textbook matrices, written out as decimals (factors multiplied in), rows for u³, u², u, 1. */
const CARDINAL: Record<string, number[][]> = {
  '0': [
    [0, 2, -2, 0],
    [0, -3, 3, 0],
    [0, 0, 0, 0],
    [0, 1, 0, 0],
  ],
  '0.5': [
    [-0.5, 1.5, -1.5, 0.5],
    [1, -2.5, 2, -0.5],
    [-0.5, 0, 0.5, 0],
    [0, 1, 0, 0],
  ],
  '1.2': [
    [-1.2, 0.8, -0.8, 1.2],
    [2.4, -1.8, 0.6, -1.2],
    [-1.2, 0, 1.2, 0],
    [0, 1, 0, 0],
  ],
};
const B_SPLINE = [
  [-1 / 6, 0.5, -0.5, 1 / 6],
  [0.5, -1, 0.5, 0],
  [-0.5, 0, 0.5, 0],
  [1 / 6, 2 / 3, 1 / 6, 0],
];
const BEZIER = [
  [-1, 3, -3, 1],
  [3, -6, 3, 0],
  [-3, 3, 0, 0],
  [1, 0, 0, 0],
];

function expectMatrix(actual: Float64Array | null, expected: number[][], what: string): void {
  expect(actual).not.toBeNull();
  for (let r = 0; r < 4; r++) {
    for (let c = 0; c < 4; c++) expectClose(actual![4 * r + c]!, expected[r]![c]!, 1e-15, `${what} M[${r}][${c}]`);
  }
}

const TEXTBOOK = (kind: SplineKind, tension: number): number[][] =>
  kind === 'cardinal'
    ? CARDINAL[String(tension)]!
    : kind === 'blended-parabola'
      ? CARDINAL['0.5']!
      : kind === 'b-spline'
        ? B_SPLINE
        : BEZIER;

describe('basisMatrix', () => {
  it('the four uniform kinds have one fixed matrix; Catmull-Rom (α), Kochanek–Bartels and natural do not', () => {
    for (const kind of FIXED_MATRIX_KINDS) expect(hasFixedMatrix(kind)).toBe(true);
    const others = SPLINE_KINDS.filter((k) => !FIXED_MATRIX_KINDS.includes(k));
    expect(others).toEqual(['catmull-rom', 'kochanek-bartels', 'natural']);
    for (const kind of others) expect(basisMatrix(kind, 0.5)).toBeNull();
  });

  it('a kind without one fixed matrix gets none (its segments show their own form)', () => {
    expect(basisMatrix('centripetal' as SplineKind, 0.5)).toBeNull();
    expect(hasFixedMatrix('natural')).toBe(false);
  });

  it('is the textbook matrix of every kind at τ = 0, 0.5 and 1.2, as decimals', () => {
    for (const kind of FIXED_MATRIX_KINDS) {
      for (const tension of [0, 0.5, 1.2])
        expectMatrix(basisMatrix(kind, tension), TEXTBOOK(kind, tension), `${kind} τ=${tension}`);
    }
  });
});

describe('blendingWeights', () => {
  it('at u = 0 and u = 1 are the last row of M and the column sums of M', () => {
    const m = basisMatrix('b-spline', 0)!;
    expect(Array.from(blendingWeights(m, 0))).toEqual([m[12], m[13], m[14], m[15]]);
    const w1 = blendingWeights(m, 1);
    for (let c = 0; c < 4; c++) expectClose(w1[c]!, m[c]! + m[4 + c]! + m[8 + c]! + m[12 + c]!);
  });

  it('are U·M and sum to 1 for every u and kind (the curve is an affine combination)', () => {
    for (const kind of FIXED_MATRIX_KINDS) {
      for (const tension of [0, 0.5, 1.2]) {
        const m = basisMatrix(kind, tension)!;
        for (let k = 0; k <= 20; k++) {
          const u = k / 20;
          const w = blendingWeights(m, u);
          const U = [u ** 3, u ** 2, u, 1];
          for (let c = 0; c < 4; c++) {
            expectClose(
              w[c]!,
              U.reduce((sum, p, r) => sum + p * m[4 * r + c]!, 0),
              1e-14,
              `${kind} w${c}(${u})`,
            );
          }
          expectClose(w[0]! + w[1]! + w[2]! + w[3]!, 1, 1e-14, `${kind} Σw(${u})`);
        }
      }
    }
  });

  it('go negative for Cardinal with τ > 0 and never for the B-spline or Bézier', () => {
    const min = (kind: SplineKind, tension: number): number => {
      let lowest = Infinity;
      for (let k = 0; k <= 100; k++)
        lowest = Math.min(lowest, ...blendingWeights(basisMatrix(kind, tension)!, k / 100));
      return lowest;
    };
    expect(min('cardinal', 0.5)).toBeLessThan(-0.05);
    expect(min('cardinal', 0)).toBeGreaterThanOrEqual(0);
    expect(min('b-spline', 0)).toBeGreaterThanOrEqual(0);
    expect(min('bezier', 0)).toBeGreaterThanOrEqual(0);
  });
});
