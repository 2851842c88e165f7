import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createPathPosition, pathPosition } from '../../src/motion/pathPosition';
import { createSpline, parameterize } from '../../src/spline';
import { expectClose, expectPointClose } from '../helpers/close';

const uneven = createSpline(
  [
    { x: 0, y: 0 },
    { x: 20, y: 0 },
    { x: 300, y: 40 },
    { x: 320, y: 200 },
  ],
  { kind: 'cardinal' },
);
const unevenArc = parameterize(uneven);

describe('path position: degenerate input', () => {
  it('is the origin with zero tangent on a path with no segments', () => {
    const empty = createSpline([], { kind: 'cardinal' });
    const p = pathPosition(parameterize(empty), empty, true, 0.5);
    expect(p).toEqual({ x: 0, y: 0, tx: 0, ty: 0, distance: 0 });
    expect(pathPosition(parameterize(empty), empty, false, 0.5)).toEqual(p);
  });

  it('clamps the fraction to [0, 1] and reads a non-finite one as 0', () => {
    for (const arcLength of [true, false]) {
      expectPointClose(pathPosition(unevenArc, uneven, arcLength, -3), { x: 0, y: 0 }, 1e-9);
      expectPointClose(pathPosition(unevenArc, uneven, arcLength, Number.NaN), { x: 0, y: 0 }, 1e-9);
      expectPointClose(pathPosition(unevenArc, uneven, arcLength, 7), { x: 320, y: 200 }, 1e-9);
    }
  });

  it('writes into the record it is given', () => {
    const out = createPathPosition();
    expect(pathPosition(unevenArc, uneven, true, 0.3, out)).toBe(out);
  });
});

describe('path position where the curve stops', () => {
  // Cardinal with τ = 0 has zero tangents at its knots: the curve stops at every control point.
  const stopping = createSpline(
    [
      { x: 0, y: 0 },
      { x: 100, y: 0 },
      { x: 100, y: 80 },
    ],
    { kind: 'cardinal', tension: 0 },
  );
  const stoppingArc = parameterize(stopping);

  it('has a tangent of exactly (0, 0) at a knot with zero derivative, in both parameterisations', () => {
    for (const arcLength of [true, false]) {
      const knot = arcLength ? stoppingArc.distanceAt(1, 0) / stoppingArc.length : 0.5;
      for (const f of [0, knot, 1]) {
        const p = pathPosition(stoppingArc, stopping, arcLength, f);
        expect({ tx: p.tx, ty: p.ty }).toEqual({ tx: 0, ty: 0 });
      }
    }
  });

  it('has a tangent of length L between the knots with arc-length parameterisation on', () => {
    const p = pathPosition(stoppingArc, stopping, true, 0.25);
    expectClose(Math.hypot(p.tx, p.ty), stoppingArc.length, 1e-9);
  });
});

describe('path position with arc-length parameterisation', () => {
  it('is the arc-length point at fraction · length, tangent of length L along the path', () => {
    const L = unevenArc.length;
    for (const f of [0, 0.1, 0.5, 0.93, 1]) {
      const p = pathPosition(unevenArc, uneven, true, f);
      const q = unevenArc.at(f * L);
      expectPointClose(p, q, 1e-12);
      expectClose(p.distance, f * L, 1e-12);
      expectClose(Math.hypot(p.tx, p.ty), L, 1e-12);
      expectClose(Math.atan2(p.ty, p.tx), q.angle, 1e-12);
    }
  });
});

describe('path position uniform in the spline parameter', () => {
  it('is the spline point at segment + u = fraction · segments, tangent dP/du · segments', () => {
    const n = uneven.segmentCount;
    for (const f of [0, 0.2, 0.5, 0.77]) {
      const tau = f * n;
      const seg = Math.floor(tau);
      const p = pathPosition(unevenArc, uneven, false, f);
      expectPointClose(p, uneven.point(seg, tau - seg), 1e-12);
      const d = uneven.derivative(seg, tau - seg);
      expectPointClose({ x: p.tx, y: p.ty }, { x: n * d.x, y: n * d.y }, 1e-12);
      expectClose(p.distance, unevenArc.distanceAt(seg, tau - seg), 1e-12);
    }
  });

  it('covers unequal distances in equal fractions when the segments differ in length', () => {
    const third = 1 / uneven.segmentCount;
    const first = pathPosition(unevenArc, uneven, false, third).distance;
    const second = pathPosition(unevenArc, uneven, false, 2 * third).distance - first;
    expect(second).toBeGreaterThan(5 * first);
  });

  it('has a tangent whose length is the rate of distance per fraction (property)', () => {
    fc.assert(
      fc.property(fc.double({ min: 0.01, max: 0.99, noNaN: true }), (f) => {
        const h = 1e-6;
        const ds =
          (pathPosition(unevenArc, uneven, false, f + h).distance -
            pathPosition(unevenArc, uneven, false, f - h).distance) /
          (2 * h);
        const p = pathPosition(unevenArc, uneven, false, f);
        expectClose(Math.hypot(p.tx, p.ty), ds, 1e-5);
      }),
      { seed: 5156, numRuns: 100 },
    );
  });
});
