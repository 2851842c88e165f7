import { curveNatural } from 'd3-shape';
import { describe, expect, it } from 'vitest';
import { affectedSegments, bezierControlPoints, createSpline, ENDS, type Point, type Spline } from '../../src/spline';
import { expectClose, expectPointClose } from '../helpers/close';
import { seededRandom } from '../helpers/random';
import { drawnCubics } from '../helpers/recordingContext';

function randomPoints(n: number, seed: number): Point[] {
  const random = seededRandom(seed);
  return Array.from({ length: n }, () => ({ x: random() * 1920, y: random() * 1080 }));
}

/** d²P/du² at u ∈ [0, 1] of a segment: 6a·u + 2b. */
function second(s: Spline, i: number, u: number): Point {
  const c = s.coefficients;
  const o = 8 * i;
  return { x: 6 * c[o]! * u + 2 * c[o + 1]!, y: 6 * c[o + 4]! * u + 2 * c[o + 5]! };
}

describe('natural: the degenerate cases', () => {
  it('no point or one point gives no segment; two points give the straight line between them', () => {
    expect(createSpline([], { kind: 'natural' }).segmentCount).toBe(0);
    expect(createSpline([{ x: 1, y: 1 }], { kind: 'natural' }).segmentCount).toBe(0);
    expect(createSpline([{ x: 1, y: 1 }], { kind: 'natural', closed: true }).segmentCount).toBe(0);
    const s = createSpline(
      [
        { x: 0, y: 0 },
        { x: 30, y: 60 },
      ],
      { kind: 'natural', closed: true },
    );
    expect(s.segmentCount).toBe(1);
    for (const u of [0, 0.25, 1]) expectPointClose(s.derivative(0, u), { x: 30, y: 60 });
  });

  it('coincident points give finite coefficients', () => {
    const p = { x: 5, y: 5 };
    for (const closed of [false, true]) {
      const s = createSpline([p, p, p, { x: 9, y: 1 }, { x: 9, y: 1 }], { kind: 'natural', closed });
      expect(Array.from(s.coefficients).every(Number.isFinite)).toBe(true);
    }
  });
});

describe('natural: the curve', () => {
  it('interpolates every point and is C² at every joint, with zero curvature at open ends', () => {
    const ps = randomPoints(15, 9);
    const s = createSpline(ps, { kind: 'natural' });
    expect(s.segmentCount).toBe(14);
    for (let i = 0; i < 14; i++) {
      expectPointClose(s.point(i, 0), ps[i]!, 1e-12, `P${i}`);
      expectPointClose(s.point(i, 1), ps[i + 1]!, 1e-12, `P${i + 1}`);
      if (i < 13) {
        expectPointClose(s.derivative(i, 1), s.derivative(i + 1, 0), 1e-12, `C¹ at ${i + 1}`);
        expectPointClose(second(s, i, 1), second(s, i + 1, 0), 1e-11, `C² at ${i + 1}`);
      }
    }
    expectPointClose(second(s, 0, 0), { x: 0, y: 0 }, 1e-9, 'start');
    expectPointClose(second(s, 13, 1), { x: 0, y: 0 }, 1e-9, 'end');
  });

  it('closed, it is periodic: C² at every joint including the one at P₀ (from three points on)', () => {
    for (const n of [3, 4, 11]) {
      const ps = randomPoints(n, 20 + n);
      const s = createSpline(ps, { kind: 'natural', closed: true });
      expect(s.segmentCount).toBe(n);
      for (let i = 0; i < n; i++) {
        const next = (i + 1) % n;
        expectPointClose(s.point(i, 0), ps[i]!);
        expectPointClose(s.point(i, 1), ps[next]!);
        expectPointClose(s.derivative(i, 1), s.derivative(next, 0), 1e-12, `C¹ at ${next}`);
        expectPointClose(second(s, i, 1), second(s, next, 0), 1e-11, `C² at ${next}`);
      }
    }
  });

  it('ignores ends: every end mode gives the same curve', () => {
    const ps = randomPoints(6, 10);
    const ref = createSpline(ps, { kind: 'natural' });
    for (const ends of ENDS) {
      expect(Array.from(createSpline(ps, { kind: 'natural', ends }).coefficients)).toEqual(
        Array.from(ref.coefficients),
      );
    }
  });

  it('equals d3-shape curveNatural on every segment to 1e-9 px', () => {
    for (const n of [3, 4, 25, 200]) {
      const ps = randomPoints(n, 50 + n);
      const cubics = drawnCubics(curveNatural, ps);
      expect(cubics.length).toBe(n - 1);
      const ours = bezierControlPoints(createSpline(ps, { kind: 'natural' }));
      cubics.forEach((c, s) => {
        [...c.from, ...c.c1, ...c.c2, ...c.to].forEach((v, k) => {
          expect(Math.abs(ours[8 * s + k]! - v), `n ${n}, segment ${s}, number ${k}`).toBeLessThanOrEqual(1e-9);
        });
      });
    }
  });

  it('moving one point changes every segment, and affectedSegments says so', () => {
    const ps = randomPoints(9, 11);
    for (const closed of [false, true]) {
      const before = createSpline(ps, { kind: 'natural', closed });
      const moved = ps.map((p, k) => (k === 0 ? { x: p.x + 1, y: p.y } : p));
      const after = createSpline(moved, { kind: 'natural', closed });
      for (let i = 0; i < before.segmentCount; i++) {
        const changed = [0, 1, 2, 3].some((k) => before.coefficients[8 * i + k] !== after.coefficients[8 * i + k]);
        expect(changed, `segment ${i}`).toBe(true);
      }
      expect(affectedSegments(9, { kind: 'natural', closed }, 0)).toEqual({ first: 0, last: before.segmentCount - 1 });
    }
  });

  it('the O(n) solve stays exact on 10,000 points', () => {
    const ps = randomPoints(10_000, 12);
    const s = createSpline(ps, { kind: 'natural', closed: true });
    for (const i of [0, 4999, 9999]) {
      const next = (i + 1) % 10_000;
      expectPointClose(s.point(i, 1), ps[next]!, 1e-12);
      expectClose(second(s, i, 1).x, second(s, next, 0).x, 1e-9, `C² at ${next}`);
    }
  });
});
