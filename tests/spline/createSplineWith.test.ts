import { describe, expect, it } from 'vitest';
import { createSpline, KIND_FILLS } from '../../src/spline/createSpline';
import { createSplineWith, FILLED_KINDS } from '../../src/spline/createSplineWith';
import { SPLINE_KINDS } from '../../src/spline/types';

const points = [
  { x: 0, y: 0 },
  { x: 100, y: 60 },
  { x: 220, y: -30 },
  { x: 300, y: 40 },
  { x: 410, y: 10 },
];

describe('createSplineWith', () => {
  it('FILLED_KINDS are exactly the kinds createSpline passes a fill for', () => {
    expect(Object.keys(KIND_FILLS).sort()).toEqual([...FILLED_KINDS].sort());
  });

  it('with no fills, builds every other kind as createSpline does, and refuses the filled ones', () => {
    for (const kind of SPLINE_KINDS) {
      if ((FILLED_KINDS as readonly string[]).includes(kind)) {
        expect(() => createSplineWith({}, points, { kind }), kind).toThrow(
          new RangeError(`The '${kind}' curve is not loaded.`),
        );
      } else {
        expect(createSplineWith({}, points, { kind }).coefficients, kind).toEqual(
          createSpline(points, { kind }).coefficients,
        );
      }
    }
    // Catmull-Rom at α = 0 is cardinal at τ = 0.5: no fill needed.
    expect(createSplineWith({}, points, { kind: 'catmull-rom', alpha: 0 }).coefficients).toEqual(
      createSpline(points, { kind: 'catmull-rom', alpha: 0 }).coefficients,
    );
  });
});
