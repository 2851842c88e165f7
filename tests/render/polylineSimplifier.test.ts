import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import type { Ctx2D } from '../../src/render/context';
import { createPolylineSimplifier } from '../../src/render/polylineSimplifier';

/** A context that records the path it is given. */
function recorder(): { ctx: Ctx2D; drawn: number[][] } {
  const drawn: number[][] = [];
  const ctx = {
    moveTo: (x: number, y: number) => drawn.push([x, y]),
    lineTo: (x: number, y: number) => drawn.push([x, y]),
  } as unknown as Ctx2D;
  return { ctx, drawn };
}

function simplify(points: readonly number[][], tolerance: number): number[][] {
  const { ctx, drawn } = recorder();
  const s = createPolylineSimplifier();
  s.begin(ctx, points[0]![0]!, points[0]![1]!, tolerance);
  for (const p of points.slice(1)) s.point(p[0]!, p[1]!);
  s.end();
  return drawn;
}

function distanceToSegment(p: number[], a: number[], b: number[]): number {
  const [px, py] = p as [number, number];
  const [ax, ay] = a as [number, number];
  const [bx, by] = b as [number, number];
  const dx = bx - ax;
  const dy = by - ay;
  const l2 = dx * dx + dy * dy;
  const t = l2 > 0 ? Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / l2)) : 0;
  return Math.hypot(px - ax - t * dx, py - ay - t * dy);
}

describe('polyline simplifier', () => {
  it('one point is a moveTo alone; two points are both drawn', () => {
    expect(simplify([[1, 2]], 0.25)).toEqual([[1, 2]]);
    expect(
      simplify(
        [
          [1, 2],
          [5, 6],
        ],
        0.25,
      ),
    ).toEqual([
      [1, 2],
      [5, 6],
    ]);
  });

  it('a straight run keeps only its ends; a right angle keeps its corner', () => {
    const line = Array.from({ length: 50 }, (_, k) => [k, 0]);
    expect(simplify(line, 0.25)).toEqual([
      [0, 0],
      [49, 0],
    ]);
    const corner = [
      ...Array.from({ length: 10 }, (_, k) => [k, 0]),
      ...Array.from({ length: 10 }, (_, k) => [9, k + 1]),
    ];
    expect(simplify(corner, 0.25)).toEqual([
      [0, 0],
      [9, 0],
      [9, 10],
    ]);
  });

  it('a path that turns back on itself keeps the turning point', () => {
    const back = [
      [0, 0],
      [5, 0],
      [10, 0],
      [5, 0],
      [0, 0],
    ];
    expect(simplify(back, 0.25)).toEqual([
      [0, 0],
      [10, 0],
      [0, 0],
    ]);
  });

  it('tolerance 0 draws every vertex', () => {
    const line = Array.from({ length: 5 }, (_, k) => [k, 0]);
    expect(simplify(line, 0)).toEqual(line);
  });

  it('every left-out vertex lies within the tolerance of the segment drawn past it; the ends stay', () => {
    const pointArb = fc.tuple(
      fc.double({ min: -50, max: 50, noNaN: true }),
      fc.double({ min: -50, max: 50, noNaN: true }),
    );
    fc.assert(
      fc.property(fc.array(pointArb, { minLength: 2, maxLength: 80 }), fc.constantFrom(0.25, 1, 5), (raw, tol) => {
        // A random walk, mostly small steps: like a finely sampled curve with some sharp turns.
        const points: number[][] = [];
        let x = 0;
        let y = 0;
        for (const [dx, dy] of raw) {
          x += dx / 10;
          y += dy / 10;
          points.push([x, y]);
        }
        const drawn = simplify(points, tol);
        expect(drawn[0]).toEqual(points[0]);
        expect(drawn[drawn.length - 1]).toEqual(points[points.length - 1]);
        // Walk the input along the drawn polyline: each drawn vertex is an input vertex, in order (up to rounding).
        let j = 0;
        for (let v = 1; v < drawn.length; v++) {
          const a = drawn[v - 1]!;
          const b = drawn[v]!;
          let k = j + 1;
          while (k < points.length && (points[k]![0] !== b[0] || points[k]![1] !== b[1])) {
            expect(distanceToSegment(points[k]!, a, b)).toBeLessThanOrEqual(tol * (1 + 1e-9));
            k++;
          }
          expect(k).toBeLessThan(points.length);
          j = k;
        }
      }),
      { seed: 99, numRuns: 300 },
    );
  });
});

describe('polyline simplifier, a run of samples', () => {
  it('draws what the same vertices given one by one draw, however the runs are split', () => {
    const pointArb = fc.tuple(
      fc.double({ min: -50, max: 50, noNaN: true }),
      fc.double({ min: -50, max: 50, noNaN: true }),
    );
    fc.assert(
      fc.property(
        fc.array(pointArb, { minLength: 2, maxLength: 80 }),
        fc.constantFrom(0, 0.1, 0.25, 1),
        fc.nat(),
        (raw, tol, cut) => {
          const flat = new Float64Array(2 * raw.length);
          let x = 0;
          let y = 0;
          raw.forEach(([dx, dy], k) => {
            x += dx / 10;
            y += dy / 10;
            flat[2 * k] = x;
            flat[2 * k + 1] = y;
          });
          const points = Array.from({ length: raw.length }, (_, k) => [flat[2 * k]!, flat[2 * k + 1]!]);
          const { ctx, drawn } = recorder();
          const s = createPolylineSimplifier();
          s.begin(ctx, flat[0]!, flat[1]!, tol);
          // Two runs, the second from any vertex after the first (the first run is empty when it is vertex 1).
          const split = 1 + (cut % (raw.length - 1));
          s.run(flat, 2, 2 * split - 2);
          s.run(flat, 2 * split, flat.length - 2);
          s.end();
          expect(drawn).toEqual(simplify(points, tol));
        },
      ),
      { seed: 7, numRuns: 300 },
    );
  });
});
