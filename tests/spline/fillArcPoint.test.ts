import { describe, expect, it } from 'vitest';
import { newArcPoint } from '../../src/spline/arcLength';
import { fillArcPoint } from '../../src/spline/fillArcPoint';
import { expectClose } from '../helpers/close';

/** Coefficients, 8 per segment [ax, bx, cx, dx, ay, by, cy, dy]. */
const coefficients = (...segments: number[][]): Float64Array => Float64Array.from(segments.flat());

/** A segment that is the single point (x, y). */
const still = (x: number, y: number): number[] => [0, 0, 0, x, 0, 0, 0, y];

describe('newArcPoint', () => {
  it('is a zeroed point at the start of segment 0, a new record each call', () => {
    const a = newArcPoint();
    expect(a).toEqual({ x: 0, y: 0, angle: 0, segment: 0, u: 0, distance: 0, tx: 0, ty: 0 });
    expect(newArcPoint()).not.toBe(a);
  });
});

describe('fillArcPoint', () => {
  it('writes position, exact tangent, its angle, and the given segment, u and distance', () => {
    // x = u³ + 2u² + 3u + 4, y = −u² + 5: at u = 0.5, x = 6.125, y = 4.75, P′ = (5.75, −1).
    const c = coefficients([1, 2, 3, 4, 0, -1, 0, 5]);
    const out = newArcPoint();
    expect(fillArcPoint(out, c, 1, 0, 0.5, 12.5)).toBe(out);
    expect(out).toEqual({
      x: 6.125,
      y: 4.75,
      tx: 5.75,
      ty: -1,
      angle: Math.atan2(-1, 5.75),
      segment: 0,
      u: 0.5,
      distance: 12.5,
    });
  });

  it('reads the coefficients of its own segment', () => {
    const c = coefficients(still(9, 9), [0, 0, 2, 1, 0, 0, -2, 3]);
    const p = fillArcPoint(newArcPoint(), c, 2, 1, 0.25, 0);
    expect([p.x, p.y, p.tx, p.ty]).toEqual([1.5, 2.5, 2, -2]);
    expectClose(p.angle, -Math.PI / 4);
  });

  it('at a stop, takes the direction of P″: outgoing at u < 1, incoming (−P″) at u = 1', () => {
    // x = (u − ½)² along x, y = 0: stops at u = ½ and turns back.
    const turn = coefficients([0, 1, -1, 0.25, 0, 0, 0, 0]);
    const p = fillArcPoint(newArcPoint(), turn, 1, 0, 0.5, 0);
    expect([p.tx, p.ty]).toEqual([0, 0]);
    expectClose(p.angle, 0);
    // x = (1 − u)², y = 2(1 − u)²: arrives at (0, 0) at u = 1 heading −(1, 2).
    const arrive = coefficients([0, 1, -2, 1, 0, 2, -4, 2]);
    expectClose(fillArcPoint(newArcPoint(), arrive, 1, 0, 1, 0).angle, Math.atan2(-2, -1));
    // Leaving (0, 0) at u = 0 along +y: x = 0, y = u².
    expectClose(fillArcPoint(newArcPoint(), coefficients([0, 0, 0, 0, 0, 1, 0, 0]), 1, 0, 0, 0).angle, Math.PI / 2);
  });

  it('where P′ and P″ both vanish, takes the direction of a (P ≈ a·u³)', () => {
    const c = coefficients([-1, 0, 0, 3, 1, 0, 0, 4]);
    const p = fillArcPoint(newArcPoint(), c, 1, 0, 0, 0);
    expect([p.x, p.y, p.tx, p.ty]).toEqual([3, 4, 0, 0]);
    expectClose(p.angle, (3 * Math.PI) / 4);
  });

  it('a tangent within 1e-9 of the derivative scale counts as zero; one just above does not', () => {
    // x = u² − εu: the tangent at u = 0 is −ε (backwards), P″ = 2 forwards; the scale is 2 + ε.
    const tiny = fillArcPoint(newArcPoint(), coefficients([0, 1, -1e-10, 0, 0, 0, 0, 0]), 1, 0, 0, 0);
    expect([tiny.tx, tiny.ty, tiny.angle]).toEqual([0, 0, 0]);
    const small = fillArcPoint(newArcPoint(), coefficients([0, 1, -1e-8, 0, 0, 0, 0, 0]), 1, 0, 0, 0);
    expect([small.tx, small.ty]).toEqual([-1e-8, 0]);
    expectClose(small.angle, Math.PI);
    // The same holds inside the limit of a stop: P″ tiny against the scale falls through to a.
    const flat = fillArcPoint(newArcPoint(), coefficients([0, 1e-10, 0, 0, 1, 0, 0, 0]), 1, 0, 0, 0);
    expectClose(flat.angle, Math.PI / 2);
  });

  it('the scale that decides a zero tangent counts every derivative coefficient of both coordinates', () => {
    // x = u² − u: at u = ½ + 1e-9 the tangent is 2e-9 along x, under 1e-9 of the scale 2 + 1 = 3: zero.
    const x = fillArcPoint(newArcPoint(), coefficients([0, 1, -1, 0, 0, 0, 0, 0]), 1, 0, 0.5 + 1e-9, 0);
    expect([x.tx, x.ty]).toEqual([0, 0]);
    const y = fillArcPoint(newArcPoint(), coefficients([0, 0, 0, 0, 0, 1, -1, 0]), 1, 0, 0.5 + 1e-9, 0);
    expect([y.tx, y.ty]).toEqual([0, 0]);
    expectClose(y.angle, Math.PI / 2);
  });

  it('at a stop, a P″ within 1e-9 of the scale is zero too and the direction is that of a', () => {
    // P′(0) = 0, P″(0) = (1e-9, 0), a = (0, 30): the scale is 90 + 1e-9, so P″ counts as zero.
    const p = fillArcPoint(newArcPoint(), coefficients([0, 5e-10, 0, 0, 30, 0, 0, 0]), 1, 0, 0, 0);
    expectClose(p.angle, Math.PI / 2);
  });

  it('a segment that is a point takes the nearer neighbour’s end direction: before for u < ½, after from ½', () => {
    // Segment 0 ends heading +x, segment 2 starts heading +y.
    const c = coefficients([0, 0, 10, 0, 0, 0, 0, 0], still(10, 0), [0, 0, 0, 10, 0, 0, 10, 0]);
    const at = (u: number): number => fillArcPoint(newArcPoint(), c, 3, 1, u, 10).angle;
    expectClose(at(0), 0);
    expectClose(at(0.49), 0);
    expectClose(at(0.5), Math.PI / 2);
    expectClose(at(1), Math.PI / 2);
    const p = fillArcPoint(newArcPoint(), c, 3, 1, 0.3, 10);
    expect([p.x, p.y, p.tx, p.ty, p.distance]).toEqual([10, 0, 0, 0, 10]);
  });

  it('without a neighbour on the nearer side, takes the other; farther neighbours only when the nearer are points', () => {
    // Segments 0 and 1 are points; segment 2 heads −y from its start; segment 3 heads +x.
    const c = coefficients(still(0, 0), still(0, 0), [0, 0, 0, 0, 0, 0, -5, 0], [0, 0, 5, 0, 0, 0, 0, -5]);
    expectClose(fillArcPoint(newArcPoint(), c, 4, 0, 0, 0).angle, -Math.PI / 2);
    expectClose(fillArcPoint(newArcPoint(), c, 4, 1, 0.2, 0).angle, -Math.PI / 2);
    // The last segment a point: its nearer (after) side is missing, the one before ends heading +y.
    const end = coefficients([0, 0, 0, 0, 0, 0, 5, 0], still(0, 5));
    expectClose(fillArcPoint(newArcPoint(), end, 2, 1, 0.9, 5).angle, Math.PI / 2);
    expectClose(fillArcPoint(newArcPoint(), end, 2, 1, 0.5, 5).angle, Math.PI / 2);
  });

  it('a path that is all points has angle 0', () => {
    const c = coefficients(still(1, 2), still(1, 2));
    const out = newArcPoint();
    out.angle = 1;
    expect(fillArcPoint(out, c, 2, 1, 0.7, 0).angle).toBe(0);
  });
});
