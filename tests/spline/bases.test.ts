import { describe, expect, it } from 'vitest';
import {
  B_SPLINE_BASIS,
  BEZIER_BASIS,
  BLENDED_PARABOLA_BASIS,
  DEFAULT_TENSION,
  basisFor,
  cardinalBasis,
  type Basis,
} from '../../src/spline';
import { expectClose } from '../helpers/close';

const scaled = (b: Basis): number[][] => b.matrix.map((row) => row.map((v) => v / b.divisor));

describe('basis matrices', () => {
  it('cardinal M(τ) is [[-τ, 2-τ, τ-2, τ], [2τ, τ-3, 3-2τ, -τ], [-τ, 0, τ, 0], [0, 1, 0, 0]]', () => {
    // τ = 0.5 written out: row 2 is [2τ, τ − 3, 3 − 2τ, −τ] = [1, −2.5, 2, −0.5].
    expect(scaled(cardinalBasis(0.5))).toEqual([
      [-0.5, 1.5, -1.5, 0.5],
      [1, -2.5, 2, -0.5],
      [-0.5, 0, 0.5, 0],
      [0, 1, 0, 0],
    ]);
    expect(scaled(cardinalBasis(2))).toEqual([
      [-2, 0, 0, 2],
      [4, -1, -1, -2],
      [-2, 0, 2, 0],
      [0, 1, 0, 0],
    ]);
  });

  it('blended-parabola, b-spline and bezier are the standard matrices with their factors', () => {
    expect(BLENDED_PARABOLA_BASIS.divisor).toBe(2);
    expect(BLENDED_PARABOLA_BASIS.matrix).toEqual([
      [-1, 3, -3, 1],
      [2, -5, 4, -1],
      [-1, 0, 1, 0],
      [0, 2, 0, 0],
    ]);
    expect(B_SPLINE_BASIS.divisor).toBe(6);
    expect(B_SPLINE_BASIS.matrix).toEqual([
      [-1, 3, -3, 1],
      [3, -6, 3, 0],
      [-3, 0, 3, 0],
      [1, 4, 1, 0],
    ]);
    expect(BEZIER_BASIS.divisor).toBe(1);
    expect(BEZIER_BASIS.matrix).toEqual([
      [-1, 3, -3, 1],
      [3, -6, 3, 0],
      [-3, 3, 0, 0],
      [1, 0, 0, 0],
    ]);
  });

  it('every basis reproduces a constant: rows sum to 0, 0, 0, 1', () => {
    for (const b of [
      cardinalBasis(-0.7),
      cardinalBasis(0),
      cardinalBasis(1.3),
      BLENDED_PARABOLA_BASIS,
      B_SPLINE_BASIS,
      BEZIER_BASIS,
    ]) {
      const sums = scaled(b).map((row) => row.reduce((s, v) => s + v, 0));
      [0, 0, 0, 1].forEach((v, r) => {
        expectClose(sums[r]!, v, 1e-15, `row ${r}`);
      });
    }
  });

  it('blended-parabola is cardinal with τ = 0.5 entry for entry', () => {
    expect(scaled(BLENDED_PARABOLA_BASIS)).toEqual(scaled(cardinalBasis(0.5)));
  });

  it('basisFor picks the table entry of each kind, with the default tension', () => {
    expect(DEFAULT_TENSION).toBe(0.5);
    expect(basisFor('cardinal')).toEqual(cardinalBasis(0.5));
    expect(basisFor('cardinal', 1.25)).toEqual(cardinalBasis(1.25));
    expect(basisFor('blended-parabola')).toBe(BLENDED_PARABOLA_BASIS);
    expect(basisFor('b-spline')).toBe(B_SPLINE_BASIS);
    expect(basisFor('bezier')).toBe(BEZIER_BASIS);
  });
});

describe('basisFor, kinds without one basis matrix', () => {
  it('catmull-rom, kochanek-bartels and natural are a TypeError naming the kind', () => {
    for (const kind of ['catmull-rom', 'kochanek-bartels', 'natural'] as const) {
      expect(() => basisFor(kind)).toThrow(TypeError);
      expect(() => basisFor(kind)).toThrow(`The ${kind} curve has no single basis matrix`);
    }
  });
});
