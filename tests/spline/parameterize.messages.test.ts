import { describe, expect, it } from 'vitest';
import { parameterize, parameterizeSteps, reparameterize, type ArcMethod } from '../../src/spline/parameterize';
import { createSpline } from '../../src/spline/createSpline';
import { CumulativeTable } from '../../src/spline/cumulativeTable';
import type { ArcLength } from '../../src/spline/arcLength';
import type { Spline } from '../../src/spline/types';
import { expectClose } from '../helpers/close';
import { handSpline } from '../helpers/cubicSpline';

/** Three straight segments along x: 0 → 10 → 30 → 60 px (x = c·u + d, y = 0). */
const line3 = (): Spline => handSpline([0, 0, 10, 0, 0, 0, 0, 0, 0, 0, 20, 10, 0, 0, 0, 0, 0, 0, 30, 30, 0, 0, 0, 0]);

/** The node distances of a table parameterize built. */
function nodes(arc: ArcLength): number[] {
  if (!(arc instanceof CumulativeTable)) throw new Error('parameterize builds a CumulativeTable');
  return Array.from(arc.cumulative);
}

/** line3 with one coefficient of one segment made non-finite. */
function poisoned(segment: number, k: number, value: number): Spline {
  const s = line3();
  s.coefficients[8 * segment + k] = value;
  return s;
}

describe('parameterize: the messages and bounds of its options', () => {
  it('an unknown method is named, with the list of methods', () => {
    expect(() => parameterize(line3(), { method: 'euler' as ArcMethod })).toThrow(
      new RangeError("Arc-length method must be 'simpson', 'gauss' or 'chords', not euler."),
    );
  });

  it('tolerance is accepted in (0, 1e-3] and refused outside, the value quoted', () => {
    expect(parameterize(line3(), { tolerance: 1e-3 }).length).toBeCloseTo(60, 9);
    expect(parameterize(line3(), { tolerance: Number.MIN_VALUE }).length).toBeCloseTo(60, 9);
    for (const tolerance of [0, -1e-6, 1.0000001e-3, Number.NaN]) {
      expect(() => parameterize(line3(), { tolerance })).toThrow(
        new RangeError(`Arc-length tolerance must be a number in (0, 1e-3], got ${tolerance}.`),
      );
    }
  });

  it('chords are accepted as an integer in [1, 65536] and refused outside, the value quoted', () => {
    expectClose(parameterize(line3(), { method: 'chords', chords: 1 }).length, 60);
    expectClose(parameterize(handSpline([0, 0, 10, 0, 0, 0, 0, 0]), { method: 'chords', chords: 65536 }).length, 10);
    for (const chords of [0, 65537, 2.5, Number.NaN]) {
      expect(() => parameterize(line3(), { method: 'chords', chords })).toThrow(
        new RangeError(`Chords per segment must be an integer in [1, 65536], got ${chords}.`),
      );
    }
  });

  it('names the first segment with a non-finite coefficient, checking all eight of every segment', () => {
    for (const [segment, k] of [
      [0, 0],
      [1, 7],
      [2, 0],
      [2, 7],
    ] as const) {
      expect(() => parameterize(poisoned(segment, k, Number.NaN))).toThrow(
        new RangeError(`Segment ${segment} has a coefficient that is not a finite number (NaN).`),
      );
    }
    expect(() => parameterize(poisoned(1, 3, Infinity), { method: 'chords' })).toThrow(
      new RangeError('Segment 1 has a coefficient that is not a finite number (Infinity).'),
    );
  });
});

describe('parameterizeSteps', () => {
  it('yields once per step of perStep segments, then returns the table parameterize builds', () => {
    const spline = line3();
    const steps = parameterizeSteps(spline, { method: 'gauss' }, 2);
    let yields = 0;
    let next = steps.next();
    while (next.done !== true) {
      yields++;
      next = steps.next();
    }
    expect(yields).toBe(2);
    expect(nodes(next.value)).toEqual(nodes(parameterize(spline)));
    expect(next.value.length).toBe(parameterize(spline).length);
  });

  it('a spline with no segments gives a table of length 0 without yielding', () => {
    const steps = parameterizeSteps(createSpline([], { kind: 'cardinal' }), {}, 3);
    const first = steps.next();
    expect(first.done).toBe(true);
    expect(first.value?.length).toBe(0);
  });

  it('refuses a bad option from the first step', () => {
    expect(() => parameterizeSteps(line3(), { tolerance: 1 }, 1).next()).toThrow(RangeError);
  });
});

describe('reparameterize: its bounds and messages', () => {
  it('names the run it refuses, with the segment count', () => {
    const arc = parameterize(line3());
    for (const [first, last] of [
      [-1, 0],
      [3, 3],
      [0, 3],
      [0.5, 1],
      [0, 1.5],
    ] as const) {
      expect(() => reparameterize(arc, line3(), first, last)).toThrow(
        new RangeError(
          `Changed segments must be integers with 0 ≤ first < 3 and last − first < 3, got ${first} … ${last}.`,
        ),
      );
    }
  });

  it('a run that wraps past the last segment re-measures its two parts and equals a full parameterize', () => {
    const before = line3();
    const after = line3();
    // Segment 2 becomes 0 → 40 px longer and segment 0 is bent: both ends of the wrapped run 2 … 3 (2, then 0).
    after.coefficients[8 * 2 + 2] = 70;
    after.coefficients[0 + 5] = 12;
    const full = parameterize(after);
    const incremental = reparameterize(parameterize(before), after, 2, 3);
    expect(incremental.length).toBe(full.length);
    expect(nodes(incremental)).toEqual(nodes(full));
  });

  it('checks the coefficients of both parts of a wrapped run, and only of the changed run', () => {
    const arc = parameterize(line3());
    expect(() => reparameterize(arc, poisoned(0, 4, Number.NaN), 2, 3)).toThrow(/^Segment 0 has a coefficient/);
    expect(() => reparameterize(arc, poisoned(2, 4, Number.NaN), 2, 3)).toThrow(/^Segment 2 has a coefficient/);
    expect(() => reparameterize(arc, poisoned(1, 0, Number.NaN), 0, 0)).not.toThrow();
    expect(() => reparameterize(arc, poisoned(1, 0, Number.NaN), 1, 1)).toThrow(/^Segment 1 has a coefficient/);
  });

  it('keeps the method, tolerance and chords of the previous table', () => {
    const arc = parameterize(line3(), { method: 'chords', chords: 3 });
    const again = reparameterize(arc, line3(), 0, 0);
    expect(again.method).toBe('chords');
    expect(nodes(again).length).toBe(3 * 3 + 1);
    const grown = reparameterize(
      arc,
      createSpline(
        [
          { x: 0, y: 0 },
          { x: 5, y: 0 },
        ],
        { kind: 'cardinal' },
      ),
      0,
      0,
    );
    expect(grown.method).toBe('chords');
    expect(nodes(grown).length).toBe(3 + 1);
  });
});
