import { describe, expect, it } from 'vitest';
import { createSpline, type Point } from '../../src/spline';
import { expectPointClose } from '../helpers/close';

// Worked values, computed by hand from the basis matrices, never from the implementation.
// The running example: P = (0,0), (1,2), (3,3), (4,0).
// Reflect phantoms: 2P₀ − P₁ = (−1,−2) and 2P₃ − P₂ = (5,−3).
const P: Point[] = [
  { x: 0, y: 0 },
  { x: 1, y: 2 },
  { x: 3, y: 3 },
  { x: 4, y: 0 },
];
const lerp = (a: Point, b: Point, u: number): Point => ({ x: a.x + (b.x - a.x) * u, y: a.y + (b.y - a.y) * u });
const add = (...terms: [number, Point][]): Point =>
  terms.reduce((s, [w, p]) => ({ x: s.x + w * p.x, y: s.y + w * p.y }), { x: 0, y: 0 });

/** Cubic Hermite between W₁ and W₂ with tangents τ(W₂ − W₀) and τ(W₃ − W₁): the cardinal definition. */
function cardinalHermite(w: readonly Point[], tau: number, u: number): Point {
  const [w0, w1, w2, w3] = w as [Point, Point, Point, Point];
  const m1 = add([tau, w2], [-tau, w0]);
  const m2 = add([tau, w3], [-tau, w1]);
  const u2 = u * u,
    u3 = u2 * u;
  return add([2 * u3 - 3 * u2 + 1, w1], [u3 - 2 * u2 + u, m1], [-2 * u3 + 3 * u2, w2], [u3 - u2, m2]);
}

/** Uniform cubic B-spline basis functions. */
function bSpline(w: readonly Point[], u: number): Point {
  const [w0, w1, w2, w3] = w as [Point, Point, Point, Point];
  const v = 1 - u;
  return add(
    [(v * v * v) / 6, w0],
    [(3 * u * u * u - 6 * u * u + 4) / 6, w1],
    [(-3 * u * u * u + 3 * u * u + 3 * u + 1) / 6, w2],
    [(u * u * u) / 6, w3],
  );
}

/** Bernstein form of a cubic Bézier. */
function bernstein(w: readonly Point[], u: number): Point {
  const [w0, w1, w2, w3] = w as [Point, Point, Point, Point];
  const v = 1 - u;
  return add([v * v * v, w0], [3 * v * v * u, w1], [3 * v * u * u, w2], [u * u * u, w3]);
}

const US = [0, 0.125, 0.25, 0.5, 0.7, 1];

describe('cardinal worked values', () => {
  it('Catmull-Rom (τ = 0.5) with reflect ends: midpoints (−W₀ + 9W₁ + 9W₂ − W₃)/16', () => {
    const s = createSpline(P, { kind: 'cardinal' });
    expect(s.segmentCount).toBe(3);
    // Window (−1,−2),(0,0),(1,2),(3,3): x = (1 + 0 + 9 − 3)/16, y = (2 + 0 + 18 − 3)/16.
    expectPointClose(s.point(0, 0.5), { x: 7 / 16, y: 17 / 16 });
    // Window P₀…P₃: x = (0 + 9 + 27 − 4)/16, y = (0 + 18 + 27 − 0)/16.
    expectPointClose(s.point(1, 0.5), { x: 2, y: 45 / 16 });
    // Window (1,2),(3,3),(4,0),(5,−3): x = (−1 + 27 + 36 − 5)/16, y = (−2 + 27 + 0 + 3)/16.
    expectPointClose(s.point(2, 0.5), { x: 57 / 16, y: 7 / 4 });
  });

  it('Catmull-Rom tangents are τ(Pᵢ₊₁ − Pᵢ₋₁), with the reflect phantom at the start', () => {
    const s = createSpline(P, { kind: 'cardinal' });
    expectPointClose(s.derivative(0, 0), { x: 1, y: 2 }); // 0.5·((1,2) − (−1,−2))
    expectPointClose(s.derivative(1, 0), { x: 1.5, y: 1.5 }); // 0.5·((3,3) − (0,0))
    expectPointClose(s.derivative(1, 1), { x: 1.5, y: -1 }); // 0.5·((4,0) − (1,2))
    expectPointClose(s.derivative(2, 1), { x: 1, y: -3 }); // 0.5·((5,−3) − (3,3))
  });

  it('Catmull-Rom matches the explicit form 0.5·(2P₁ + (−P₀+P₂)u + (2P₀−5P₁+4P₂−P₃)u² + (−P₀+3P₁−3P₂+P₃)u³)', () => {
    const s = createSpline(P, { kind: 'cardinal' });
    const [p0, p1, p2, p3] = P as [Point, Point, Point, Point];
    for (const u of US) {
      const expected = add(
        [0.5 * (-u + 2 * u * u - u * u * u), p0],
        [0.5 * (2 - 5 * u * u + 3 * u * u * u), p1],
        [0.5 * (u + 4 * u * u - 3 * u * u * u), p2],
        [0.5 * (-u * u + u * u * u), p3],
      );
      expectPointClose(s.point(1, u), expected);
    }
  });

  it('other tensions: midpoint (−τW₀ + (4+τ)W₁ + (4+τ)W₂ − τW₃)/8 and the Hermite form', () => {
    const one = createSpline(P, { kind: 'cardinal', tension: 1 });
    expectPointClose(one.point(1, 0.5), { x: 2, y: 25 / 8 }); // ((5 + 15 − 4)/8, (10 + 15)/8)
    expectPointClose(one.derivative(1, 0), { x: 3, y: 3 });
    const zero = createSpline(P, { kind: 'cardinal', tension: 0 });
    expectPointClose(zero.point(1, 0.5), { x: 2, y: 2.5 }); // (W₁ + W₂)/2
    expectPointClose(zero.derivative(1, 0), { x: 0, y: 0 });
    for (const tau of [-0.5, 0, 0.3, 1, 2]) {
      const s = createSpline(P, { kind: 'cardinal', tension: tau });
      for (const u of US) expectPointClose(s.point(1, u), cardinalHermite(P, tau, u), 1e-12, `τ=${tau} u=${u}`);
    }
  });

  it('duplicate ends repeat the end points as phantoms', () => {
    const s = createSpline(P, { kind: 'cardinal', ends: 'duplicate' });
    expect(s.segmentCount).toBe(3);
    // Window (0,0),(0,0),(1,2),(3,3): ((0 + 9 − 3)/16, (18 − 3)/16).
    expectPointClose(s.point(0, 0.5), { x: 3 / 8, y: 15 / 16 });
    expectPointClose(s.derivative(0, 0), { x: 0.5, y: 1 });
    // Window (1,2),(3,3),(4,0),(4,0): ((−1 + 27 + 36 − 4)/16, (−2 + 27)/16).
    expectPointClose(s.point(2, 0.5), { x: 29 / 8, y: 25 / 16 });
    expectPointClose(s.point(2, 1), { x: 4, y: 0 });
  });

  it('ends none gives only the inner segment', () => {
    const s = createSpline(P, { kind: 'cardinal', ends: 'none' });
    expect(s.segmentCount).toBe(1);
    expectPointClose(s.point(0, 0), { x: 1, y: 2 });
    expectPointClose(s.point(0, 0.5), { x: 2, y: 45 / 16 });
    expectPointClose(s.point(0, 1), { x: 3, y: 3 });
  });

  it('closed: n segments over the windows Pᵢ₋₁…Pᵢ₊₂ mod n', () => {
    const s = createSpline(P, { kind: 'cardinal', closed: true });
    expect(s.segmentCount).toBe(4);
    // Segment 0: (4,0),(0,0),(1,2),(3,3) → ((−4 + 9 − 3)/16, (18 − 3)/16).
    expectPointClose(s.point(0, 0.5), { x: 1 / 8, y: 15 / 16 });
    // Segment 3: (3,3),(4,0),(0,0),(1,2) → ((−3 + 36 − 1)/16, (−3 − 2)/16); it runs P₃ → P₀.
    expectPointClose(s.point(3, 0.5), { x: 2, y: -5 / 16 });
    expectPointClose(s.point(3, 0), { x: 4, y: 0 });
    expectPointClose(s.point(3, 1), { x: 0, y: 0 });
    expectPointClose(s.derivative(0, 0), { x: -1.5, y: 1 }); // 0.5·(P₁ − P₃) = 0.5·((1,2) − (4,0))
  });
});

describe('blended-parabola worked values', () => {
  it('midpoints are (−W₀ + 9W₁ + 9W₂ − W₃)/16 and the curve interpolates', () => {
    // [1/8, 1/4, 1/2, 1] · ½[[-1,3,-3,1],[2,-5,4,-1],[-1,0,1,0],[0,2,0,0]] = (−1, 9, 9, −1)/16.
    const s = createSpline(P, { kind: 'blended-parabola' });
    expect(s.segmentCount).toBe(3);
    expectPointClose(s.point(0, 0.5), { x: 7 / 16, y: 17 / 16 });
    expectPointClose(s.point(1, 0.5), { x: 2, y: 45 / 16 });
    expectPointClose(s.point(2, 0.5), { x: 57 / 16, y: 7 / 4 });
    for (let i = 0; i < 3; i++) {
      expectPointClose(s.point(i, 0), P[i]!);
      expectPointClose(s.point(i, 1), P[i + 1]!);
    }
  });

  it('duplicate, none and closed windows', () => {
    expectPointClose(createSpline(P, { kind: 'blended-parabola', ends: 'duplicate' }).point(0, 0.5), {
      x: 3 / 8,
      y: 15 / 16,
    });
    const none = createSpline(P, { kind: 'blended-parabola', ends: 'none' });
    expect(none.segmentCount).toBe(1);
    expectPointClose(none.point(0, 0.5), { x: 2, y: 45 / 16 });
    const closed = createSpline(P, { kind: 'blended-parabola', closed: true });
    expect(closed.segmentCount).toBe(4);
    expectPointClose(closed.point(3, 0.5), { x: 2, y: -5 / 16 });
  });
});

describe('b-spline worked values', () => {
  it('reflect ends: starts on P₀, ends on Pₙ₋₁; joints (W₀ + 4W₁ + W₂)/6, midpoints (W₀ + 23W₁ + 23W₂ + W₃)/48', () => {
    const s = createSpline(P, { kind: 'b-spline' });
    expect(s.segmentCount).toBe(3);
    // Window (−1,−2),(0,0),(1,2),(3,3): P(0) = ((−1 + 1)/6, (−2 + 2)/6) = P₀.
    expectPointClose(s.point(0, 0), { x: 0, y: 0 });
    expectPointClose(s.point(0, 0.5), { x: 25 / 48, y: 47 / 48 }); // ((−1 + 23 + 3)/48, (−2 + 46 + 3)/48)
    // Window P₀…P₃.
    expectPointClose(s.point(1, 0), { x: 7 / 6, y: 11 / 6 }); // ((4 + 3)/6, (8 + 3)/6)
    expectPointClose(s.point(1, 0.5), { x: 2, y: 115 / 48 }); // ((23 + 69 + 4)/48, (46 + 69)/48)
    expectPointClose(s.derivative(1, 0), { x: 1.5, y: 1.5 }); // (W₂ − W₀)/2
    // Window (1,2),(3,3),(4,0),(5,−3): P(1) = ((3 + 16 + 5)/6, (3 + 0 − 3)/6) = P₃.
    expectPointClose(s.point(2, 1), { x: 4, y: 0 });
    for (const u of US) expectPointClose(s.point(1, u), bSpline(P, u), 1e-12, `u=${u}`);
  });

  it('duplicate ends start at (P₀ + 4P₀ + P₁)/6', () => {
    const s = createSpline(P, { kind: 'b-spline', ends: 'duplicate' });
    expectPointClose(s.point(0, 0), { x: 1 / 6, y: 1 / 3 });
    // Window (1,2),(3,3),(4,0),(4,0): ((3 + 16 + 4)/6, (3 + 0 + 0)/6) — short of P₃.
    expectPointClose(s.point(2, 1), { x: 23 / 6, y: 1 / 2 });
  });

  it('closed: segment 0 starts at (P₃ + 4P₀ + P₁)/6', () => {
    const s = createSpline(P, { kind: 'b-spline', closed: true });
    expect(s.segmentCount).toBe(4);
    expectPointClose(s.point(0, 0), { x: 5 / 6, y: 1 / 3 });
    expectPointClose(s.point(3, 1), { x: 5 / 6, y: 1 / 3 });
  });
});

describe('bezier worked values', () => {
  const P4 = { x: 5, y: 5 };
  const P5 = { x: 7, y: 4 };

  it('four points: one cubic, midpoint (P₀ + 3P₁ + 3P₂ + P₃)/8, P′(0) = 3(P₁ − P₀)', () => {
    const s = createSpline(P, { kind: 'bezier' });
    expect(s.segmentCount).toBe(1);
    expectPointClose(s.point(0, 0.5), { x: 2, y: 15 / 8 }); // ((3 + 9 + 4)/8, (6 + 9)/8)
    expectPointClose(s.derivative(0, 0), { x: 3, y: 6 });
    expectPointClose(s.derivative(0, 1), { x: 3, y: -9 }); // 3(P₃ − P₂)
    for (const u of US) expectPointClose(s.point(0, u), bernstein(P, u), 1e-12, `u=${u}`);
  });

  it('five points: the fifth makes a final linear segment', () => {
    const s = createSpline([...P, P4], { kind: 'bezier' });
    expect(s.segmentCount).toBe(2);
    for (const u of US) expectPointClose(s.point(1, u), lerp(P[3]!, P4, u));
    expectPointClose(s.derivative(1, 0.3), { x: 1, y: 5 });
    // Exactly linear: no u³ or u² terms.
    expect(Array.from(s.coefficients.subarray(8, 16))).toEqual([0, 0, 1, 4, 0, 0, 5, 0]);
  });

  it('six points: the last two make a final quadratic segment', () => {
    const s = createSpline([...P, P4, P5], { kind: 'bezier' });
    expect(s.segmentCount).toBe(2);
    // Q = (4,0),(5,5),(7,4): P(½) = (Q₀ + 2Q₁ + Q₂)/4 = ((4 + 10 + 7)/4, (10 + 4)/4).
    expectPointClose(s.point(1, 0.5), { x: 21 / 4, y: 7 / 2 });
    expectPointClose(s.derivative(1, 0), { x: 2, y: 10 }); // 2(Q₁ − Q₀)
    expectPointClose(s.derivative(1, 1), { x: 4, y: -2 }); // 2(Q₂ − Q₁)
    expectPointClose(s.point(1, 1), P5);
    expect(s.coefficients[8]).toBe(0);
    expect(s.coefficients[12]).toBe(0);
  });

  it('seven points: two cubics sharing the anchor P₃', () => {
    const p6 = { x: 9, y: 0 };
    const s = createSpline([...P, P4, P5, p6], { kind: 'bezier' });
    expect(s.segmentCount).toBe(2);
    expectPointClose(s.point(0, 1), P[3]!);
    expectPointClose(s.point(1, 0), P[3]!);
    // (P₃ + 3P₄ + 3P₅ + P₆)/8 = ((4 + 15 + 21 + 9)/8, (15 + 12)/8).
    expectPointClose(s.point(1, 0.5), { x: 49 / 8, y: 27 / 8 });
  });

  it('closed: over P₀ … Pₙ₋₁, P₀', () => {
    const three = createSpline(P.slice(0, 3), { kind: 'bezier', closed: true });
    expect(three.segmentCount).toBe(1);
    expectPointClose(three.point(0, 0.5), { x: 3 / 2, y: 15 / 8 }); // ((3 + 9 + 0)/8, (6 + 9)/8)
    expectPointClose(three.point(0, 1), P[0]!);
    const four = createSpline(P, { kind: 'bezier', closed: true });
    expect(four.segmentCount).toBe(2);
    expectPointClose(four.point(1, 0.5), { x: 2, y: 0 }); // the line P₃ → P₀
    const five = createSpline([...P, P4], { kind: 'bezier', closed: true });
    expect(five.segmentCount).toBe(2);
    // Quadratic (4,0),(5,5),(0,0): ((4 + 10 + 0)/4, (0 + 10 + 0)/4).
    expectPointClose(five.point(1, 0.5), { x: 7 / 2, y: 5 / 2 });
    expectPointClose(five.point(1, 1), P[0]!);
  });
});
