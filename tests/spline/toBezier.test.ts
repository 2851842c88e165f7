import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bezierControlPoints, createSpline, type Point } from '../../src/spline';
import { expectClose } from '../helpers/close';
import { splineOptions } from '../helpers/splineArbitraries';

describe('bezierControlPoints', () => {
  it('no segments give an empty array', () => {
    expect(bezierControlPoints(createSpline([], { kind: 'cardinal' })).length).toBe(0);
  });

  it('gives back the control points of a cubic Bézier', () => {
    const ps = [0, 0, 1, 2, 3, 3, 4, 0];
    const s = createSpline(
      [0, 1, 2, 3].map((i) => ({ x: ps[2 * i]!, y: ps[2 * i + 1]! })),
      { kind: 'bezier' },
    );
    const out = bezierControlPoints(s);
    expect(out.length).toBe(8);
    ps.forEach((v, k) => {
      expectClose(out[k]!, v, 1e-12, `entry ${k}`);
    });
  });

  it('degree-elevates a final linear segment to thirds', () => {
    const s = createSpline(
      [
        { x: 0, y: 0 },
        { x: 1, y: 2 },
        { x: 3, y: 3 },
        { x: 4, y: 0 },
        { x: 7, y: 6 },
      ],
      { kind: 'bezier' },
    );
    const seg = Array.from(bezierControlPoints(s).subarray(8, 16));
    [4, 0, 5, 2, 6, 4, 7, 6].forEach((v, k) => {
      expectClose(seg[k]!, v, 1e-12, `entry ${k}`);
    });
  });

  it('Catmull-Rom segment i has inner points Pᵢ ± (Pᵢ₊₁ − Pᵢ₋₁)/6', () => {
    // P₀…P₃ = (0,0),(1,2),(3,3),(4,0); segment 1: P₁ + 0.5·(3,3)/3 = (1.5, 2.5), P₂ − 0.5·(3,−2)/3 = (2.5, 10/3).
    const s = createSpline(
      [
        { x: 0, y: 0 },
        { x: 1, y: 2 },
        { x: 3, y: 3 },
        { x: 4, y: 0 },
      ],
      { kind: 'cardinal' },
    );
    const seg = Array.from(bezierControlPoints(s).subarray(8, 16));
    [1, 2, 1.5, 2.5, 2.5, 10 / 3, 3, 3].forEach((v, k) => {
      expectClose(seg[k]!, v, 1e-12, `entry ${k}`);
    });
  });

  it('the Bernstein form of the control points reproduces every segment', () => {
    const coord = fc.double({ min: -1000, max: 1000, noNaN: true });
    const opts = splineOptions();
    fc.assert(
      fc.property(fc.array(fc.record({ x: coord, y: coord }), { maxLength: 10 }), opts, (ps, o) => {
        const s = createSpline(ps, o);
        const b = bezierControlPoints(s);
        expect(b.length).toBe(8 * s.segmentCount);
        for (let i = 0; i < s.segmentCount; i++) {
          for (const u of [0, 0.3, 0.5, 1]) {
            const v = 1 - u;
            const w = [v * v * v, 3 * v * v * u, 3 * v * u * u, u * u * u];
            const at = (axis: number): number => w.reduce((sum, wk, k) => sum + wk * b[8 * i + 2 * k + axis]!, 0);
            const p: Point = s.point(i, u);
            expectClose(at(0) / 8000, p.x / 8000, 1e-12, `x of ${i} at ${u}`);
            expectClose(at(1) / 8000, p.y / 8000, 1e-12, `y of ${i} at ${u}`);
          }
        }
      }),
      { seed: 0xbe21e4, numRuns: 200 },
    );
  });
});
