import { curveCatmullRom, curveCatmullRomClosed } from 'd3-shape';
import { CatmullRomCurve3, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { affectedSegments, bezierControlPoints, createSpline, ENDS, type Point } from '../../src/spline';
import { expectPointClose } from '../helpers/close';
import { seededRandom } from '../helpers/random';
import { drawnCubics, type DrawnCubic } from '../helpers/recordingContext';

/** The peers' agreement bound, px. */
const PEER_TOL = 1e-9;

function randomPoints(n: number, seed: number): Point[] {
  const random = seededRandom(seed);
  return Array.from({ length: n }, () => ({ x: random() * 1920, y: random() * 1080 }));
}

function expectWithin(actual: number, expected: number, what: string): void {
  if (!(Math.abs(actual - expected) <= PEER_TOL)) {
    expect.fail(
      `${what}: ${actual} differs from ${expected} by ${Math.abs(actual - expected)} (allowed ${PEER_TOL} px)`,
    );
  }
}

/** Our segment's Bézier points against one cubic d3 drew. */
function expectSameCubic(ours: Float64Array, s: number, cubic: DrawnCubic) {
  const o = 8 * s;
  const theirs = [...cubic.from, ...cubic.c1, ...cubic.c2, ...cubic.to];
  theirs.forEach((v, k) => {
    expectWithin(ours[o + k]!, v, `segment ${s}, Bézier number ${k}`);
  });
}

describe('catmull-rom: the degenerate cases', () => {
  it('no point or one point gives no segment, two points one segment through both', () => {
    expect(createSpline([], { kind: 'catmull-rom' }).segmentCount).toBe(0);
    expect(createSpline([{ x: 1, y: 2 }], { kind: 'catmull-rom' }).segmentCount).toBe(0);
    const s = createSpline(
      [
        { x: 0, y: 0 },
        { x: 30, y: 40 },
      ],
      { kind: 'catmull-rom' },
    );
    expect(s.segmentCount).toBe(1);
    expectPointClose(s.point(0, 0), { x: 0, y: 0 });
    expectPointClose(s.point(0, 1), { x: 30, y: 40 });
  });

  it('coincident consecutive points (a double click) give finite coefficients and a zero tangent there', () => {
    const ps: Point[] = [
      { x: 0, y: 0 },
      { x: 100, y: 0 },
      { x: 100, y: 0 },
      { x: 200, y: 50 },
      { x: 200, y: 50 },
      { x: 200, y: 50 },
      { x: 300, y: 0 },
    ];
    for (const alpha of [0.25, 0.5, 1]) {
      for (const ends of ENDS) {
        for (const closed of [false, true]) {
          const s = createSpline(ps, { kind: 'catmull-rom', alpha, ends, closed });
          expect(Array.from(s.coefficients).every(Number.isFinite)).toBe(true);
        }
      }
      const s = createSpline(ps, { kind: 'catmull-rom', alpha });
      // Segment 1 runs from P₁ to P₂ = P₁: it stays on that point.
      for (const u of [0, 0.5, 1]) expectPointClose(s.point(1, u), { x: 100, y: 0 });
      // Next to the zero-length chord P₁P₂ the end derivatives vanish (d3's convention).
      expectPointClose(s.derivative(0, 1), { x: 0, y: 0 });
      expectPointClose(s.derivative(2, 0), { x: 0, y: 0 });
    }
  });

  it('α out of [0, 1] is a RangeError naming alpha and its range', () => {
    const ps = randomPoints(4, 1);
    for (const alpha of [-0.1, 1.5, NaN]) {
      expect(() => createSpline(ps, { kind: 'catmull-rom', alpha })).toThrow(RangeError);
      expect(() => createSpline(ps, { kind: 'catmull-rom', alpha })).toThrow(/alpha must be a number in \[0, 1\]/);
    }
  });
});

describe('catmull-rom: the curve', () => {
  it('interpolates every control point, open with every end mode and closed', () => {
    const ps = randomPoints(9, 2);
    for (const alpha of [0.5, 1, 0.3]) {
      for (const ends of ['reflect', 'duplicate'] as const) {
        const s = createSpline(ps, { kind: 'catmull-rom', alpha, ends });
        expect(s.segmentCount).toBe(8);
        ps.slice(0, -1).forEach((p, i) => {
          expectPointClose(s.point(i, 0), p, 1e-12, `P${i}`);
        });
        expectPointClose(s.point(7, 1), ps[8]!);
      }
      const closed = createSpline(ps, { kind: 'catmull-rom', alpha, closed: true });
      expect(closed.segmentCount).toBe(9);
      ps.forEach((p, i) => {
        expectPointClose(closed.point(i, 0), p);
        expectPointClose(closed.point((i + 8) % 9, 1), p);
      });
    }
  });

  it('α = 0 equals cardinal at τ = 0.5 exactly', () => {
    const ps = randomPoints(12, 3);
    for (const ends of ENDS) {
      for (const closed of [false, true]) {
        const a = createSpline(ps, { kind: 'catmull-rom', alpha: 0, ends, closed });
        const b = createSpline(ps, { kind: 'cardinal', tension: 0.5, ends, closed });
        expect(Array.from(a.coefficients)).toEqual(Array.from(b.coefficients));
      }
    }
  });

  it('is G¹ at every joint: one direction, the speeds in the ratio of the knot intervals', () => {
    const ps = randomPoints(10, 4);
    for (const alpha of [0.5, 1]) {
      const s = createSpline(ps, { kind: 'catmull-rom', alpha, closed: true });
      const n = ps.length;
      // Segment i spans the knot interval |Pᵢ₊₁ − Pᵢ|^α scaled to u ∈ [0, 1], so dP/du ∝ that interval.
      const interval = (i: number) => Math.hypot(ps[(i + 1) % n]!.x - ps[i]!.x, ps[(i + 1) % n]!.y - ps[i]!.y) ** alpha;
      for (let i = 0; i < n; i++) {
        const next = (i + 1) % n;
        const ratio = interval(next) / interval(i);
        const d = s.derivative(i, 1);
        expectPointClose(s.derivative(next, 0), { x: d.x * ratio, y: d.y * ratio }, 1e-9, `joint ${i}`);
      }
    }
  });

  it('centripetal and chordal keep a segment from running back where uniform does (a loop or cusp)', () => {
    // A short chord after a long one: the uniform curve swings back against the direction of P₁P₂.
    const ps: Point[] = [
      { x: 0, y: 0 },
      { x: 100, y: 0 },
      { x: 105, y: 5 },
      { x: 105, y: 100 },
    ];
    /** The least dot product of dP/du with the chord P₁P₂ along the one segment (ends 'none'). */
    const leastForward = (alpha: number): number => {
      const s = createSpline(ps, { kind: 'catmull-rom', alpha, ends: 'none' });
      let least = Infinity;
      for (let k = 0; k <= 400; k++) {
        const d = s.derivative(0, k / 400);
        least = Math.min(least, d.x * 5 + d.y * 5);
      }
      return least;
    };
    expect(leastForward(0)).toBeLessThan(0);
    expect(leastForward(0.5)).toBeGreaterThan(0);
    expect(leastForward(1)).toBeGreaterThan(0);
  });

  it('moving a point changes the four segments around it, as for cardinal', () => {
    expect(affectedSegments(10, { kind: 'catmull-rom' }, 5)).toEqual({ first: 3, last: 6 });
    expect(affectedSegments(10, { kind: 'catmull-rom', alpha: 0 }, 5)).toEqual({ first: 3, last: 6 });
  });
});

describe('catmull-rom against d3-shape curveCatmullRom.alpha', () => {
  // d3 starts and ends with a zero-length chord (it repeats the end points): our ends 'duplicate'.
  for (const alpha of [0.25, 0.5, 1]) {
    it(`α = ${alpha}: every segment equals d3's with ends 'duplicate', the interior ones with 'reflect'`, () => {
      for (const n of [3, 4, 17]) {
        const ps = randomPoints(n, 10 + n);
        const cubics = drawnCubics(curveCatmullRom.alpha(alpha), ps);
        expect(cubics.length).toBe(n - 1);
        const dup = bezierControlPoints(createSpline(ps, { kind: 'catmull-rom', alpha, ends: 'duplicate' }));
        cubics.forEach((c, s) => {
          expectSameCubic(dup, s, c);
        });
        const reflect = bezierControlPoints(createSpline(ps, { kind: 'catmull-rom', alpha, ends: 'reflect' }));
        for (let s = 1; s < n - 2; s++) expectSameCubic(reflect, s, cubics[s]!);
      }
    });

    it(`α = ${alpha}: the closed curve equals d3's curveCatmullRomClosed`, () => {
      const ps = randomPoints(11, 30);
      const cubics = drawnCubics(curveCatmullRomClosed.alpha(alpha), ps);
      expect(cubics.length).toBe(11);
      const ours = bezierControlPoints(createSpline(ps, { kind: 'catmull-rom', alpha, closed: true }));
      for (const c of cubics) {
        // d3 starts its closed curve at P₁; match each cubic to our segment starting where it starts.
        const s = ps.findIndex((p) => p.x === c.from[0] && p.y === c.from[1]);
        expect(s).toBeGreaterThanOrEqual(0);
        expectSameCubic(ours, s, c);
      }
    });
  }
});

describe('catmull-rom against three.js CatmullRomCurve3', () => {
  // three.js extends an open curve by reflected phantoms, 2P₀ − P₁ and 2Pₙ₋₁ − Pₙ₋₂: our ends 'reflect'.
  for (const [type, alpha] of [
    ['centripetal', 0.5],
    ['chordal', 1],
  ] as const) {
    for (const closed of [false, true]) {
      it(`'${type}' (α = ${alpha}), ${closed ? 'closed' : 'open'}: the same points along every segment`, () => {
        const ps = randomPoints(13, closed ? 41 : 40);
        const curve = new CatmullRomCurve3(
          ps.map((p) => new Vector3(p.x, p.y, 0)),
          closed,
          type,
        );
        const s = createSpline(ps, { kind: 'catmull-rom', alpha, closed });
        const spans = closed ? ps.length : ps.length - 1;
        expect(s.segmentCount).toBe(spans);
        const out = new Vector3();
        for (let i = 0; i < spans; i++) {
          for (const u of [0, 0.125, 0.5, 0.8]) {
            curve.getPoint((i + u) / spans, out);
            const p = s.point(i, u);
            expectWithin(p.x, out.x, `segment ${i} at u = ${u}, x`);
            expectWithin(p.y, out.y, `segment ${i} at u = ${u}, y`);
          }
        }
      });
    }
  }
});
