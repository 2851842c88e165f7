import { describe, expect, it } from 'vitest';
import { DEFAULT_ALPHA, resolveOptions } from '../../src/spline/resolveOptions';
import { ENDS, SPLINE_KINDS, type SplineOptions } from '../../src/spline/types';

/** Options as a JavaScript caller or a loaded document may pass them: any value in any field. */
const loose = (o: Record<string, unknown>): SplineOptions => o as unknown as SplineOptions;

describe('resolveOptions: defaults', () => {
  it('fills tension 0.5, open, ends reflect, α 0.5, T = C = B = 0 and no per-point overrides', () => {
    expect(DEFAULT_ALPHA).toBe(0.5);
    expect(resolveOptions({ kind: 'cardinal' })).toEqual({
      kind: 'cardinal',
      tension: 0.5,
      closed: false,
      ends: 'reflect',
      alpha: 0.5,
      kb: { tension: 0, continuity: 0, bias: 0 },
      tcb: [],
    });
  });

  it('keeps every value it is given, a partial kb filled with zeros, the tcb array as given', () => {
    const tcb = [undefined, { bias: 0.25 }];
    const r = resolveOptions({
      kind: 'kochanek-bartels',
      tension: -3,
      closed: true,
      ends: 'none',
      alpha: 1,
      kb: { continuity: -1 },
      tcb,
    });
    expect(r).toEqual({
      kind: 'kochanek-bartels',
      tension: -3,
      closed: true,
      ends: 'none',
      alpha: 1,
      kb: { tension: 0, continuity: -1, bias: 0 },
      tcb,
    });
    expect(r.tcb).toBe(tcb);
    expect(resolveOptions({ kind: 'cardinal', kb: { tension: 1, bias: -1 } }).kb).toEqual({
      tension: 1,
      continuity: 0,
      bias: -1,
    });
  });

  it('accepts every listed kind and ends mode, and the ends of every range', () => {
    for (const kind of SPLINE_KINDS) {
      for (const ends of ENDS) expect(resolveOptions({ kind, ends })).toMatchObject({ kind, ends });
    }
    expect(resolveOptions({ kind: 'catmull-rom', alpha: 0 }).alpha).toBe(0);
    expect(resolveOptions({ kind: 'catmull-rom', alpha: 1 }).alpha).toBe(1);
    const edge = { tension: -1, continuity: 1, bias: -1 };
    expect(resolveOptions({ kind: 'kochanek-bartels', kb: edge }).kb).toEqual(edge);
    expect(resolveOptions({ kind: 'kochanek-bartels', tcb: [{ tension: 1, continuity: -1, bias: 1 }] }).tcb).toEqual([
      { tension: 1, continuity: -1, bias: 1 },
    ]);
  });
});

describe('resolveOptions: the messages of what it refuses', () => {
  it('an unknown kind or ends mode: a TypeError listing the valid ones', () => {
    expect(() => resolveOptions(loose({ kind: 'hermite' }))).toThrow(
      new TypeError(
        'Unknown spline kind "hermite"; use one of cardinal, blended-parabola, b-spline, bezier, catmull-rom, ' +
          'kochanek-bartels, natural.',
      ),
    );
    expect(() => resolveOptions(loose({}))).toThrow(
      new TypeError(`Unknown spline kind undefined; use one of ${SPLINE_KINDS.join(', ')}.`),
    );
    expect(() => resolveOptions(loose({ kind: 'cardinal', ends: 'wrap' }))).toThrow(
      new TypeError('Unknown ends mode "wrap"; use one of reflect, duplicate, none.'),
    );
  });

  it('a tension that is not a finite number: a RangeError', () => {
    for (const [tension, shown] of [
      [Number.NaN, 'NaN'],
      [Infinity, 'Infinity'],
      ['1', '1'],
      [null, 'null'],
    ] as const) {
      expect(() => resolveOptions(loose({ kind: 'cardinal', tension }))).toThrow(
        new RangeError(`Tension must be a finite number; got ${shown}.`),
      );
    }
  });

  it('α outside [0, 1] or not a finite number: a RangeError naming alpha', () => {
    for (const [alpha, shown] of [
      [-0.01, '-0.01'],
      [1.01, '1.01'],
      [Number.NaN, 'NaN'],
      [-Infinity, '-Infinity'],
      ['0.5', '0.5'],
    ] as const) {
      expect(() => resolveOptions(loose({ kind: 'catmull-rom', alpha }))).toThrow(
        new RangeError(`alpha must be a number in [0, 1]; got ${shown}.`),
      );
    }
  });

  it('kb that is not an object, or a parameter outside [−1, 1]: an error naming the field', () => {
    expect(() => resolveOptions(loose({ kind: 'kochanek-bartels', kb: 3 }))).toThrow(
      new TypeError('kb must be an object {tension?, continuity?, bias?}; got 3.'),
    );
    expect(() => resolveOptions({ kind: 'kochanek-bartels', kb: { tension: 1.5 } })).toThrow(
      new RangeError('kb.tension must be a number in [-1, 1]; got 1.5.'),
    );
    expect(() => resolveOptions({ kind: 'kochanek-bartels', kb: { continuity: -1.5 } })).toThrow(
      new RangeError('kb.continuity must be a number in [-1, 1]; got -1.5.'),
    );
    expect(() => resolveOptions({ kind: 'kochanek-bartels', kb: { bias: 2 } })).toThrow(
      new RangeError('kb.bias must be a number in [-1, 1]; got 2.'),
    );
  });

  it('tcb that is not an array, or an entry that is not an object or is out of range: an error naming the entry', () => {
    expect(() => resolveOptions(loose({ kind: 'kochanek-bartels', tcb: { 0: {} } }))).toThrow(
      new TypeError('tcb must be an array with one entry per control point.'),
    );
    expect(() => resolveOptions(loose({ kind: 'kochanek-bartels', tcb: [undefined, 'x'] }))).toThrow(
      new TypeError('tcb[1] must be an object {tension?, continuity?, bias?}; got x.'),
    );
    expect(() => resolveOptions({ kind: 'kochanek-bartels', tcb: [{}, undefined, { continuity: 1.25 }] })).toThrow(
      new RangeError('tcb[2].continuity must be a number in [-1, 1]; got 1.25.'),
    );
  });
});
