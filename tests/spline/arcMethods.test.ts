import { describe, expect, it } from 'vitest';
import { ARC_METHODS, parameterizeWith } from '../../src/spline/arcMethods';
import { GAUSS_MEASURE } from '../../src/spline/gaussMeasure';
import { MEASURES, parameterize } from '../../src/spline/parameterize';
import { catmullRomSpline } from '../helpers/cubicSpline';

const spline = catmullRomSpline([
  { x: 0, y: 0 },
  { x: 120, y: 80 },
  { x: 260, y: -40 },
  { x: 400, y: 60 },
  { x: 520, y: 0 },
]);

describe('parameterizeWith', () => {
  it('with every measure, builds the table parameterize builds, for each method', () => {
    for (const method of ARC_METHODS) {
      const a = parameterizeWith(MEASURES, spline, { method });
      const b = parameterize(spline, { method });
      expect(a.method).toBe(method);
      expect(a.length).toBe(b.length);
      for (const s of [0, 0.3, 0.71].map((f) => f * b.length)) expect(a.at(s)).toEqual(b.at(s));
    }
  });

  it('with some measures, measures with those and refuses a method it lacks', () => {
    const gauss = parameterizeWith({ gauss: GAUSS_MEASURE }, spline);
    expect(gauss.length).toBe(parameterize(spline).length);
    expect(() => parameterizeWith({ gauss: GAUSS_MEASURE }, spline, { method: 'simpson' })).toThrow(
      new RangeError("The 'simpson' arc-length method is not loaded."),
    );
    // A method that is no method is named as before.
    expect(() => parameterizeWith({}, spline, { method: 'euler' as never })).toThrow(/must be 'simpson', 'gauss' or/);
  });
});
