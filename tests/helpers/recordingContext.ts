import { line, type CurveFactory } from 'd3-shape';
import type { Point } from '../../src/spline';

/** One cubic Bézier piece a d3 curve drew: its start point (the pen before the call) and its three points. */
export interface DrawnCubic {
  readonly from: readonly [number, number];
  readonly c1: readonly [number, number];
  readonly c2: readonly [number, number];
  readonly to: readonly [number, number];
}

/**
 * A d3-shape path context that records every bezierCurveTo with the pen position before it, so a d3 curve's
 * exact geometry can be compared with ours (d3 draws, it never returns coordinates).
 */
export function recordingContext(): {
  cubics: DrawnCubic[];
  lines: number;
  moveTo(x: number, y: number): void;
  lineTo(x: number, y: number): void;
  bezierCurveTo(x1: number, y1: number, x2: number, y2: number, x: number, y: number): void;
  closePath(): void;
} {
  let pen: [number, number] = [NaN, NaN];
  const cubics: DrawnCubic[] = [];
  const ctx = {
    cubics,
    lines: 0,
    moveTo(x: number, y: number) {
      pen = [x, y];
    },
    lineTo(x: number, y: number) {
      ctx.lines++;
      pen = [x, y];
    },
    bezierCurveTo(x1: number, y1: number, x2: number, y2: number, x: number, y: number) {
      cubics.push({ from: pen, c1: [x1, y1], c2: [x2, y2], to: [x, y] });
      pen = [x, y];
    },
    closePath() {
      // d3's closed curves end on their first point with a cubic; nothing is drawn here.
    },
  };
  return ctx;
}

/** The cubics d3-shape draws for `points` with `curve` (each with the pen position before it). */
export function drawnCubics(curve: CurveFactory, points: readonly Point[]): DrawnCubic[] {
  const ctx = recordingContext();
  // d3's line only calls moveTo, lineTo, bezierCurveTo and closePath: the recorder is all of the
  // CanvasRenderingContext2D it uses.
  line<Point>()
    .x((p) => p.x)
    .y((p) => p.y)
    .curve(curve)
    .context(ctx as unknown as CanvasRenderingContext2D)(points);
  return ctx.cubics;
}
