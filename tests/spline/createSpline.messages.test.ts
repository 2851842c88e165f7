import { describe, expect, it } from 'vitest';
import { createSpline, segmentCountFor, splineFromCoefficients, type Point } from '../../src/spline';

// The UI shows these messages as they are, so their wording is part of the contract: each names what is wrong
// and what to use instead.
describe('createSpline: the messages of bad input', () => {
  it('a missing point (a hole, null or a number) is a TypeError naming its index', () => {
    const holes = [{ x: 0, y: 0 }, undefined, { x: 2, y: 0 }] as unknown as Point[];
    const message = 'Point 1 is missing; every control point must be an {x, y} object.';
    expect(() => createSpline(holes, { kind: 'cardinal' })).toThrow(new TypeError(message));
    for (const entry of [null, 3, 'p']) {
      const points = [{ x: 0, y: 0 }, entry, { x: 2, y: 0 }] as unknown as Point[];
      expect(() => createSpline(points, { kind: 'bezier' })).toThrow(new TypeError(message));
    }
  });

  it('a non-finite coordinate is a RangeError quoting both coordinates', () => {
    const points = [
      { x: 0, y: 0 },
      { x: 1, y: Number.NaN },
    ];
    expect(() => createSpline(points, { kind: 'cardinal' })).toThrow(
      new RangeError('Point 1 has a non-finite coordinate (x = 1, y = NaN); every coordinate must be a finite number.'),
    );
    expect(() => createSpline([{ x: -Infinity, y: 4 }], { kind: 'natural' })).toThrow(
      new RangeError(
        'Point 0 has a non-finite coordinate (x = -Infinity, y = 4); every coordinate must be a finite number.',
      ),
    );
  });
});

describe('segmentCountFor: the message of a bad count', () => {
  it('quotes the count it refuses', () => {
    expect(() => segmentCountFor(2.5, { kind: 'cardinal' })).toThrow(
      new RangeError('Point count must be a non-negative integer; got 2.5.'),
    );
  });
});

describe('splineFromCoefficients: the messages of bad input', () => {
  it('a length that is not a multiple of 8 names the length', () => {
    expect(() => splineFromCoefficients(new Float64Array(12))).toThrow(
      new RangeError('Coefficients come 8 per segment; got 12 numbers.'),
    );
  });

  it('a segment out of range names the valid range, or says there are none', () => {
    const two = splineFromCoefficients(new Float64Array(16));
    const range = (segment: number) =>
      new RangeError(`Segment ${String(segment)} is out of range: use an integer in [0, 1].`);
    for (const bad of [-1, 2, 0.5, Number.NaN]) {
      expect(() => two.point(bad, 0)).toThrow(range(bad));
      expect(() => two.derivative(bad, 0)).toThrow(range(bad));
    }
    expect(two.point(1, 0)).toEqual({ x: 0, y: 0 });
    expect(() => splineFromCoefficients(new Float64Array(0)).point(0, 0)).toThrow(
      new RangeError('Segment 0 does not exist: this spline has no segments.'),
    );
  });

  it('u = NaN is a RangeError asking for a number in [0, 1], from point and derivative alike', () => {
    const s = splineFromCoefficients(new Float64Array([1, 2, 3, 4, 0, 0, -1, 5]));
    const message = new RangeError('The curve parameter u is NaN; use a number in [0, 1].');
    expect(() => s.point(0, Number.NaN)).toThrow(message);
    expect(() => s.derivative(0, Number.NaN)).toThrow(message);
  });

  it('clamps u to [0, 1] at both ends, the ends themselves included', () => {
    // x = u³ + 2u² + 3u + 4: x(0) = 4, x(1) = 10, x′(0) = 3, x′(1) = 10.
    const s = splineFromCoefficients(new Float64Array([1, 2, 3, 4, 0, 0, -1, 5]));
    expect(s.point(0, -0.5)).toEqual({ x: 4, y: 5 });
    expect(s.point(0, 0)).toEqual({ x: 4, y: 5 });
    expect(s.point(0, 1)).toEqual({ x: 10, y: 4 });
    expect(s.point(0, 1.5)).toEqual({ x: 10, y: 4 });
    expect(s.derivative(0, -2)).toEqual({ x: 3, y: -1 });
    expect(s.derivative(0, 3)).toEqual({ x: 10, y: -1 });
  });
});
