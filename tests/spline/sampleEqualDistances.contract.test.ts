import { describe, expect, it } from 'vitest';
import { parameterize } from '../../src/spline/parameterize';
import { sampleEqualDistances } from '../../src/spline/sampleEqualDistances';
import { handSpline } from '../helpers/cubicSpline';
import { expectClose } from '../helpers/close';
import { foreignArc } from '../helpers/foreignArc';

/** 0 → 10 px along x, a segment that stays at (10, 0), then up to (10, 20). */
const withStop = parameterize(handSpline([0, 0, 10, 0, 0, 0, 0, 0, 0, 0, 0, 10, 0, 0, 0, 0, 0, 0, 0, 10, 0, 0, 20, 0]));

describe('sampleEqualDistances: its messages', () => {
  it('names a bad step, a short buffer and a path without segments', () => {
    expect(() => {
      sampleEqualDistances(withStop, -2, 2, new Float64Array(4));
    }).toThrow(new RangeError('The step between samples must be a finite number ≥ 0 px, got -2.'));
    expect(() => {
      sampleEqualDistances(withStop, 1, 3, new Float64Array(5));
    }).toThrow(new RangeError('The buffer holds 5 numbers; 3 samples need 6.'));
    expect(() => {
      sampleEqualDistances(parameterize(handSpline([])), 1, 1, new Float64Array(2));
    }).toThrow(new RangeError('The path has no segments: it needs more control points.'));
    for (const stride of [0, 1.5, -2, Number.NaN]) {
      expect(() => {
        sampleEqualDistances(withStop, 1, 3, new Float64Array(6), false, 0, stride);
      }).toThrow(new RangeError(`The stride between samples written must be a whole number ≥ 1, got ${stride}.`));
    }
  });

  it('a buffer of exactly 2 · count numbers is enough; nothing is checked when there is nothing to write', () => {
    const out = new Float64Array(6);
    sampleEqualDistances(withStop, 5, 3, out);
    expect(Array.from(out).map((v) => Math.round(v * 1e9) / 1e9)).toEqual([0, 0, 5, 0, 10, 0]);
    expect(() => {
      sampleEqualDistances(withStop, -1, 2, out, false, 2);
    }).not.toThrow();
  });
});

describe('sampleEqualDistances: across a stop and at the end', () => {
  for (const [name, arc] of [
    ['the arc table', withStop],
    ['another ArcLength', foreignArc(withStop)],
  ] as const) {
    it(`${name}: samples at 0, 5, 10, 15, 20, 25, 30 px and the end with lastAtEnd`, () => {
      const out = new Float64Array(16);
      sampleEqualDistances(arc, 5, 8, out, true);
      const expected = [0, 0, 5, 0, 10, 0, 10, 5, 10, 10, 10, 15, 10, 20, 10, 20];
      expected.forEach((v, i) => {
        expectClose(out[i]!, v, 1e-9, `out[${i}]`);
      });
    });

    it(`${name}: from > 0 writes only k = from … count − 1`, () => {
      const out = new Float64Array(10).fill(-1);
      sampleEqualDistances(arc, 6, 5, out, false, 3);
      expect(Array.from(out.subarray(0, 6))).toEqual([-1, -1, -1, -1, -1, -1]);
      expectClose(out[6]!, 10, 1e-9);
      expectClose(out[7]!, 8, 1e-9);
      expectClose(out[8]!, 10, 1e-9);
      expectClose(out[9]!, 14, 1e-9);
    });
  }

  for (const [name, arc] of [
    ['the arc table', withStop],
    ['another ArcLength', foreignArc(withStop)],
  ] as const) {
    it(`${name}: a stride writes only the multiples of it from \`from\` on, each as a stride of 1 writes it`, () => {
      const every = new Float64Array(2 * 13);
      sampleEqualDistances(arc, 2.5, 13, every, true);
      for (const [stride, from] of [
        [3, 0],
        [3, 4],
        [4, 1],
        [12, 0],
        [13, 0],
        [5, 11],
      ] as const) {
        const out = new Float64Array(2 * 13).fill(-1);
        sampleEqualDistances(arc, 2.5, 13, out, true, from, stride);
        for (let k = 0; k < 13; k++) {
          const written = k >= from && k % stride === 0;
          for (const c of [2 * k, 2 * k + 1]) {
            if (written) expectClose(out[c]!, every[c]!, 1e-9, `stride ${stride}, from ${from}: out[${c}]`);
            else expect(out[c], `stride ${stride}, from ${from}: out[${c}] untouched`).toBe(-1);
          }
        }
      }
    });
  }

  it('a step of 0 puts every sample at the start, except the end with lastAtEnd', () => {
    const out = new Float64Array(6);
    sampleEqualDistances(withStop, 0, 3, out, true);
    expect(Array.from(out.subarray(0, 4))).toEqual([0, 0, 0, 0]);
    expectClose(out[4]!, 10, 1e-9);
    expectClose(out[5]!, 20, 1e-9);
  });

  it('a final segment of length 0: the end sample is its point', () => {
    const arc = parameterize(handSpline([0, 0, 10, 0, 0, 0, 0, 0, 0, 0, 0, 10, 0, 0, 0, 7]));
    const out = new Float64Array(4);
    sampleEqualDistances(arc, 20, 2, out);
    expect(Array.from(out)).toEqual([0, 0, 10, 7]);
  });
});
