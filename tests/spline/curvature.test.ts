import { describe, expect, it } from 'vitest';
import { createSpline, splineFromCoefficients } from '../../src/spline';
import { curvature, curvatureComb } from '../../src/spline/curvature';
import { expectClose } from '../helpers/close';

describe('curvature', () => {
  it('is 0 on a straight line and where the curve stops', () => {
    const line = splineFromCoefficients(Float64Array.from([0, 0, 10, 0, 0, 0, 5, 0]));
    expect(curvature(line, 0, 0.3)).toBe(0);
    const still = splineFromCoefficients(Float64Array.from([0, 0, 0, 1, 0, 0, 0, 2]));
    expect(curvature(still, 0, 0.5)).toBe(0);
  });

  it('of the parabola (u, u²) is 2/(1 + 4u²)^(3/2), positive turning towards +y', () => {
    const parabola = splineFromCoefficients(Float64Array.from([0, 0, 1, 0, 0, 1, 0, 0]));
    for (const u of [0, 0.25, 0.5, 1]) expectClose(curvature(parabola, 0, u), 2 / (1 + 4 * u * u) ** 1.5);
    const flipped = splineFromCoefficients(Float64Array.from([0, 0, 1, 0, 0, -1, 0, 0]));
    expectClose(curvature(flipped, 0, 0), -2);
  });
});

describe('curvatureComb', () => {
  it('has no teeth on an empty spline', () => {
    expect(curvatureComb(createSpline([], { kind: 'cardinal' }), 8, 1000).length).toBe(0);
  });

  it('puts a tooth of length scale·|κ| on the curve, normal to it, away from the centre of curvature', () => {
    const parabola = splineFromCoefficients(Float64Array.from([0, 0, 1, 0, 0, 1, 0, 0]));
    const comb = curvatureComb(parabola, 4, 10);
    expect(comb.length).toBe(4 * 5);
    // u = 0: P = (0, 0), κ = 2, the centre of curvature is at +y: the tooth points to −y, 20 px long.
    expect(Array.from(comb.slice(0, 4))).toEqual([0, 0, 0, -20]);
    for (let k = 0; k < 5; k++) {
      const u = k / 4;
      const [x, y, tx, ty] = comb.slice(4 * k, 4 * k + 4);
      expectClose(Math.hypot(tx! - x!, ty! - y!), 10 * curvature(parabola, 0, u));
      // normal: (tip − P) · P′ = 0 with P′ = (1, 2u)
      expectClose((tx! - x!) * 1 + (ty! - y!) * 2 * u, 0, 1e-12);
    }
  });

  it('reuses a buffer that is large enough', () => {
    const spline = createSpline(
      [
        { x: 0, y: 0 },
        { x: 50, y: 40 },
        { x: 100, y: 0 },
      ],
      { kind: 'cardinal' },
    );
    const buffer = new Float64Array(100);
    const comb = curvatureComb(spline, 3, 1, buffer);
    expect(comb.buffer).toBe(buffer.buffer);
    expect(comb.length).toBe(4 * 2 * 4);
  });
});
