import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createSpline, sampleSpline, type Point } from '../../src/spline';
import { expectClose } from '../helpers/close';
import { splineOptions } from '../helpers/splineArbitraries';
import { SPLINE_KINDS } from '../../src/spline/types';

const P: Point[] = [
  { x: 0, y: 0 },
  { x: 1, y: 2 },
  { x: 3, y: 3 },
  { x: 4, y: 0 },
];

describe('sampleSpline', () => {
  it('no segments give an empty array', () => {
    expect(sampleSpline(createSpline([], { kind: 'cardinal' }), 8).length).toBe(0);
    expect(sampleSpline(createSpline([{ x: 1, y: 1 }], { kind: 'bezier' }), 1).length).toBe(0);
    expect(sampleSpline(createSpline(P.slice(0, 3), { kind: 'b-spline', ends: 'none' }), 4).length).toBe(0);
  });

  it('a grain that is not an integer ≥ 1 throws a RangeError saying so', () => {
    const s = createSpline(P, { kind: 'cardinal' });
    for (const grain of [0, -1, 1.5, Number.NaN, Infinity]) {
      expect(() => sampleSpline(s, grain)).toThrow(RangeError);
      expect(() => sampleSpline(s, grain)).toThrow(/integer ≥ 1/);
    }
    // Checked even when there is nothing to sample.
    expect(() => sampleSpline(createSpline([], { kind: 'cardinal' }), 0)).toThrow(RangeError);
  });

  it('grain 1 of Catmull-Rom gives exactly the control points', () => {
    const out = sampleSpline(createSpline(P, { kind: 'cardinal' }), 1);
    expect(out.length).toBe(8);
    const expected = [0, 0, 1, 2, 3, 3, 4, 0];
    expected.forEach((v, k) => {
      expectClose(out[k]!, v, 1e-12, `sample ${k}`);
    });
  });

  it('grain 2 of a cubic Bézier: start, midpoint (P₀ + 3P₁ + 3P₂ + P₃)/8, end', () => {
    const out = sampleSpline(createSpline(P, { kind: 'bezier' }), 2);
    expect(Array.from(out)).toEqual([0, 0, 2, 15 / 8, 4, 0]);
  });

  it('has 2·(segmentCount·grain + 1) numbers matching point(i, j/grain), joints once', () => {
    const coord = fc.double({ min: -500, max: 500, noNaN: true });
    const opts = splineOptions();
    fc.assert(
      fc.property(
        fc.array(fc.record({ x: coord, y: coord }), { maxLength: 10 }),
        opts,
        fc.integer({ min: 1, max: 20 }),
        (ps, o, grain) => {
          const s = createSpline(ps, o);
          const out = sampleSpline(s, grain);
          const count = s.segmentCount;
          expect(out.length).toBe(count === 0 ? 0 : 2 * (count * grain + 1));
          for (let i = 0; i < count; i++) {
            for (let j = 0; j <= grain; j++) {
              if (j === grain && i < count - 1) continue; // the joint is the next segment's j = 0
              const k = 2 * (i * grain + j);
              const p = s.point(i, j / grain);
              expectClose(out[k]! / 500, p.x / 500, 1e-13, `x of ${i}:${j}`);
              expectClose(out[k + 1]! / 500, p.y / 500, 1e-13, `y of ${i}:${j}`);
            }
          }
        },
      ),
      { seed: 0x5a3b1e, numRuns: 200 },
    );
  });

  it('closed curves end where they start', () => {
    for (const kind of SPLINE_KINDS) {
      const out = sampleSpline(createSpline(P, { kind, closed: true }), 5);
      expectClose(out[out.length - 2]!, out[0]!, 1e-12, `${kind} x`);
      expectClose(out[out.length - 1]!, out[1]!, 1e-12, `${kind} y`);
    }
  });

  it('writes into a large enough out buffer instead of allocating', () => {
    const s = createSpline(P, { kind: 'cardinal' });
    const fresh = sampleSpline(s, 4);
    const exact = new Float64Array(fresh.length);
    expect(sampleSpline(s, 4, exact)).toBe(exact);
    expect(Array.from(exact)).toEqual(Array.from(fresh));
    const roomy = new Float64Array(fresh.length + 10).fill(-7);
    const view = sampleSpline(s, 4, roomy);
    expect(view.buffer).toBe(roomy.buffer);
    expect(view.length).toBe(fresh.length);
    expect(Array.from(view)).toEqual(Array.from(fresh));
    expect(roomy[fresh.length]).toBe(-7); // past the samples, untouched
    const small = new Float64Array(3);
    const grown = sampleSpline(s, 4, small);
    expect(grown).not.toBe(small);
    expect(Array.from(grown)).toEqual(Array.from(fresh));
  });
});
