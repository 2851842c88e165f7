import { CatmullRomCurve3, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { affectedSegments, createSpline, ENDS, type Point } from '../../src/spline';
import { expectClose, expectPointClose } from '../helpers/close';
import { seededRandom } from '../helpers/random';

function randomPoints(n: number, seed: number): Point[] {
  const random = seededRandom(seed);
  return Array.from({ length: n }, () => ({ x: random() * 1920, y: random() * 1080 }));
}

// The running example: P = (0,0), (1,2), (3,3), (4,0); tangents computed by hand from Kochanek & Bartels
// (1984) eqs. 8–9, never from the implementation.
const P: Point[] = [
  { x: 0, y: 0 },
  { x: 1, y: 2 },
  { x: 3, y: 3 },
  { x: 4, y: 0 },
];

describe('kochanek-bartels: the degenerate cases', () => {
  it('no point or one point gives no segment, two points one segment through both', () => {
    expect(createSpline([], { kind: 'kochanek-bartels' }).segmentCount).toBe(0);
    expect(createSpline([{ x: 3, y: 4 }], { kind: 'kochanek-bartels' }).segmentCount).toBe(0);
    const s = createSpline(P.slice(0, 2), { kind: 'kochanek-bartels', kb: { tension: 0.3, bias: 0.2 } });
    expect(s.segmentCount).toBe(1);
    expectPointClose(s.point(0, 0), P[0]!);
    expectPointClose(s.point(0, 1), P[1]!);
  });

  it('coincident points give finite coefficients', () => {
    const ps = [P[0]!, P[1]!, P[1]!, P[1]!, P[2]!];
    for (const ends of ENDS) {
      const s = createSpline(ps, { kind: 'kochanek-bartels', ends, kb: { continuity: -1, bias: 1 } });
      expect(Array.from(s.coefficients).every(Number.isFinite)).toBe(true);
    }
  });

  it('a value out of [−1, 1] is a RangeError naming the option and its range', () => {
    expect(() => createSpline(P, { kind: 'kochanek-bartels', kb: { tension: 1.5 } })).toThrow(
      /kb\.tension must be a number in \[-1, 1\]/,
    );
    expect(() => createSpline(P, { kind: 'kochanek-bartels', kb: { continuity: -2 } })).toThrow(RangeError);
    expect(() => createSpline(P, { kind: 'kochanek-bartels', tcb: [undefined, undefined, { bias: NaN }] })).toThrow(
      /tcb\[2\]\.bias must be a number in \[-1, 1\]/,
    );
  });
});

describe('kochanek-bartels: the curve', () => {
  it('T = C = B = 0 equals cardinal at τ = 0.5, with every end mode and closed', () => {
    const ps = randomPoints(12, 5);
    for (const ends of ENDS) {
      for (const closed of [false, true]) {
        const a = createSpline(ps, { kind: 'kochanek-bartels', ends, closed });
        const b = createSpline(ps, { kind: 'cardinal', tension: 0.5, ends, closed });
        expect(a.segmentCount).toBe(b.segmentCount);
        a.coefficients.forEach((v, k) => {
          expectClose(v, b.coefficients[k]!, 1e-12, `coefficient ${k}`);
        });
      }
    }
  });

  it('TCB tension T is cardinal τ = (1 − T)/2 when C = B = 0', () => {
    const ps = randomPoints(9, 6);
    for (const t of [-1, -0.4, 0.5, 1]) {
      const a = createSpline(ps, { kind: 'kochanek-bartels', kb: { tension: t } });
      const b = createSpline(ps, { kind: 'cardinal', tension: (1 - t) / 2 });
      a.coefficients.forEach((v, k) => {
        expectClose(v, b.coefficients[k]!, 1e-12, `T = ${t}, coefficient ${k}`);
      });
    }
  });

  it('T = C = B = 0 equals three.js CatmullRomCurve3 type catmullrom at tension 0.5', () => {
    const ps = randomPoints(10, 7);
    const curve = new CatmullRomCurve3(
      ps.map((p) => new Vector3(p.x, p.y, 0)),
      false,
      'catmullrom',
      0.5,
    );
    const s = createSpline(ps, { kind: 'kochanek-bartels' });
    const out = new Vector3();
    for (let i = 0; i < s.segmentCount; i++) {
      for (const u of [0, 0.3, 0.75]) {
        curve.getPoint((i + u) / (ps.length - 1), out);
        const p = s.point(i, u);
        expect(Math.abs(p.x - out.x)).toBeLessThanOrEqual(1e-9);
        expect(Math.abs(p.y - out.y)).toBeLessThanOrEqual(1e-9);
      }
    }
  });

  it('continuity and bias give the tangents of the paper at P₁ (worked by hand)', () => {
    // At P₁ with T = 0, C = 0.5, B = 0.25: chords in = P₁ − P₀ = (1, 2), out = P₂ − P₁ = (2, 1).
    // Leaving:  (1.25·1.5/2)(1, 2) + (0.75·0.5/2)(2, 1) = 0.9375(1, 2) + 0.1875(2, 1) = (1.3125, 2.0625).
    // Arriving: (1.25·0.5/2)(1, 2) + (0.75·1.5/2)(2, 1) = 0.3125(1, 2) + 0.5625(2, 1) = (1.4375, 1.1875).
    const s = createSpline(P, { kind: 'kochanek-bartels', kb: { continuity: 0.5, bias: 0.25 } });
    expectPointClose(s.derivative(1, 0), { x: 1.3125, y: 2.0625 });
    expectPointClose(s.derivative(0, 1), { x: 1.4375, y: 1.1875 });
    // The point is still passed through from both sides.
    expectPointClose(s.point(0, 1), P[1]!);
    expectPointClose(s.point(1, 0), P[1]!);
  });

  it('continuity −1 makes a corner: the tangents into and out of the point are its two chords', () => {
    const s = createSpline(P, { kind: 'kochanek-bartels', kb: { continuity: -1 } });
    // C = −1: leaving = 0·in + 1·out, arriving = 1·in + 0·out.
    expectPointClose(s.derivative(1, 0), { x: 2, y: 1 });
    expectPointClose(s.derivative(0, 1), { x: 1, y: 2 });
  });

  it('a per-point override changes only the two segments meeting at that point', () => {
    const ps = randomPoints(8, 8);
    const base = createSpline(ps, { kind: 'kochanek-bartels', kb: { tension: 0.2 } });
    const tcb = [undefined, undefined, undefined, { bias: 0.6, continuity: -0.3 }];
    const over = createSpline(ps, { kind: 'kochanek-bartels', kb: { tension: 0.2 }, tcb });
    for (let i = 0; i < base.segmentCount; i++) {
      const same = Array.from(base.coefficients.subarray(8 * i, 8 * i + 8)).every(
        (v, k) => v === over.coefficients[8 * i + k],
      );
      expect(same, `segment ${i}`).toBe(i !== 2 && i !== 3);
    }
    // The override's missing tension falls back to kb's, not to 0.
    const full = createSpline(ps, {
      kind: 'kochanek-bartels',
      kb: { tension: 0.2 },
      tcb: [undefined, undefined, undefined, { tension: 0.2, bias: 0.6, continuity: -0.3 }],
    });
    expect(Array.from(full.coefficients)).toEqual(Array.from(over.coefficients));
  });

  it('affectedSegments drops a segment whose chord weight on the point vanishes', () => {
    expect(affectedSegments(10, { kind: 'kochanek-bartels' }, 5)).toEqual({ first: 3, last: 6 });
    // T = 1 everywhere: zero tangents, each segment depends on its own two points only.
    expect(affectedSegments(10, { kind: 'kochanek-bartels', kb: { tension: 1 } }, 5)).toEqual({ first: 4, last: 5 });
    // B = 1 at P₄: the tangent arriving at P₄ ignores P₅, so segment 3 (P₃ → P₄) does too.
    const tcb = [];
    tcb[4] = { bias: 1 };
    expect(affectedSegments(10, { kind: 'kochanek-bartels', tcb }, 5)).toEqual({ first: 4, last: 6 });
  });
});
