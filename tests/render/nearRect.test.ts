import { describe, expect, it } from 'vitest';
import { drawPath, pathLayers, useSnappedDots, type PathPicture } from '../../src/render/drawPath';
import { NEAR_RECT } from '../../src/render/nearRect';
import { drawSnappedDots, prepareSnappedDots } from '../../src/render/snappedDots';
import type { Ctx2D } from '../../src/render/context';

/** A 2D context that records the polygon's subpaths: each start with the dash offset then, and each vertex. */
function recorder(width: number, height: number) {
  const ops: { kind: 'move' | 'line'; x: number; y: number; offset: number }[] = [];
  const ctx = {
    canvas: { width, height },
    lineDashOffset: 0,
    getTransform: () => ({ a: 1, e: 0, d: 1, f: 0 }),
    setLineDash: () => undefined,
    beginPath: () => undefined,
    stroke: () => undefined,
    moveTo(x: number, y: number) {
      ops.push({ kind: 'move', x, y, offset: ctx.lineDashOffset });
    },
    lineTo(x: number, y: number) {
      ops.push({ kind: 'line', x, y, offset: ctx.lineDashOffset });
    },
  };
  return { ctx: ctx as unknown as Ctx2D, ops };
}

/** Where the dash pattern stands at each vertex the recorded subpaths pass (the first time), mod `period`. */
function phases(ops: ReturnType<typeof recorder>['ops'], period: number): Map<string, number> {
  const at = new Map<string, number>();
  let along = 0;
  let px = 0,
    py = 0;
  for (const op of ops) {
    along = op.kind === 'move' ? op.offset : along + Math.hypot(op.x - px, op.y - py);
    px = op.x;
    py = op.y;
    const key = `${op.x},${op.y}`;
    if (!at.has(key)) at.set(key, along % period);
  }
  return at;
}

describe('a redraw within a rectangle (nearRect)', () => {
  // A zigzag of 400 points over four rows: the rectangle meets edges of several runs, far apart in the list.
  const points = Array.from({ length: 400 }, (_, i) => {
    const row = Math.floor(i / 100);
    const k = i % 100;
    return { x: 5 + (row % 2 === 0 ? k : 99 - k) * 7.3, y: 20 + row * 9 + (k % 2) * 4.1 };
  });
  const pic: PathPicture = {
    points,
    closed: false,
    samples: new Float64Array(0),
    grain: 1,
    markers: new Float64Array(0),
    density: 0,
    markersAlongPath: true,
    showPolygon: true,
    showCurve: false,
    showMarkers: false,
  };
  const polygon = (within: [number, number, number, number] | null) =>
    pathLayers({ lines: true, curve: false, markers: false, points: false, within });

  it('draws the polygon edges near it only, each subpath with the dash offset the whole polygon has there', () => {
    useSnappedDots(drawSnappedDots, prepareSnappedDots, NEAR_RECT);
    const period = 7;
    for (const live of [null, { index: 250, first: 248, last: 251 }]) {
      const part = live === null ? ({ kind: 'all' } as const) : ({ kind: 'except', live } as const);
      const whole = recorder(800, 60);
      drawPath(whole.ctx, pic, 1, 1, part, polygon(null));
      const expected = phases(whole.ops, period);
      const near = recorder(800, 60);
      const rect: [number, number, number, number] = [300, 25, 420, 45];
      drawPath(near.ctx, pic, 1, 1, part, polygon(rect));
      const starts = near.ops.filter((op) => op.kind === 'move');
      expect(starts.length).toBeGreaterThan(2);
      // Fewer vertices: only the edges near the rectangle.
      expect(near.ops.length).toBeLessThan(whole.ops.length / 4);
      for (const op of starts) {
        const want = expected.get(`${op.x},${op.y}`);
        expect(want, `vertex (${op.x}, ${op.y}) is drawn whole`).toBeDefined();
        const d = Math.abs(op.offset - want!);
        expect(Math.min(d, period - d)).toBeLessThan(1e-9);
      }
    }
  });
});

describe('a live region drawn alone (nearRect.liveSegments, liveEdges)', () => {
  /** inRun of drawPath: whether segment k of `count` lies in first … last (wrapping). */
  const inRun = (k: number, first: number, last: number, count: number) =>
    last >= first &&
    count > 0 &&
    (last - first + 1 >= count || (((k - first) % count) + count) % count <= last - first);

  it('lists exactly the segments and edges a live region covers, ascending', () => {
    for (const count of [1, 2, 5, 12]) {
      for (let first = -2; first < count + 2; first++) {
        for (let last = first - 1; last <= first + count + 1; last++) {
          const want = Array.from({ length: count }, (_, k) => k).filter((k) => inRun(k, first, last, count));
          expect(
            Array.from(NEAR_RECT.liveSegments({ index: 0, first, last }, count)),
            `${count}: ${first}…${last}`,
          ).toEqual(want);
        }
      }
    }
    for (const n of [1, 2, 3, 7]) {
      for (const closed of [false, true]) {
        const edges = closed ? n : n - 1;
        for (let index = 0; index < n; index++) {
          const prev = closed ? (index - 1 + n) % n : index - 1;
          const want = Array.from({ length: Math.max(0, edges) }, (_, j) => j).filter((j) => j === index || j === prev);
          expect(Array.from(NEAR_RECT.liveEdges(index, n, edges, closed)), `${n} ${closed} ${index}`).toEqual(want);
        }
      }
    }
  });

  it('draws what looking at every segment and edge draws: the same subpaths, with the same dash offsets', () => {
    for (const closed of [false, true]) {
      const points = Array.from({ length: 60 }, (_, i) => ({ x: 10 + 11 * i, y: 30 + (i % 3) * 7 }));
      const ring = closed ? [...points, points[0]!] : points;
      const samples = new Float64Array(ring.flatMap((p) => [p.x, p.y]));
      const pic: PathPicture = {
        points,
        closed,
        samples,
        grain: 1,
        markers: new Float64Array(0),
        density: 0,
        markersAlongPath: true,
        showPolygon: true,
        showCurve: true,
        showMarkers: false,
      };
      const layers = pathLayers({ lines: true, markers: false, points: false });
      for (const index of [0, 1, 30, 59]) {
        const span = { index, first: index - 2, last: index + 1 };
        const live = closed ? span : { index, first: Math.max(0, span.first), last: Math.min(58, span.last) };
        const part = { kind: 'only', live } as const;
        const drawn = (installed: boolean) => {
          useSnappedDots(drawSnappedDots, prepareSnappedDots, installed ? NEAR_RECT : null);
          const r = recorder(700, 60);
          drawPath(r.ctx, pic, 1, 1, part, layers);
          return r.ops;
        };
        const every = drawn(false);
        expect(every.length).toBeGreaterThanOrEqual(4);
        expect(drawn(true), `closed ${closed}, point ${index}`).toEqual(every);
      }
    }
    useSnappedDots(drawSnappedDots, prepareSnappedDots, NEAR_RECT);
  });
});
