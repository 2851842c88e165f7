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
