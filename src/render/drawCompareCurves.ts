import type { Ctx2D } from './context';

/** One curve drawn for comparison: a polyline of the same points under other settings. */
export interface CompareCurve {
  /** The polyline, world px, x/y interleaved (sampleSpline's layout). */
  readonly samples: Float64Array;
  /** Stroke colour (CSS). */
  readonly colour: string;
  /** Stroke width, CSS px whatever the zoom. */
  readonly width: number;
  /** Dash and gap lengths, CSS px; empty for a solid line. */
  readonly dash: readonly number[];
}

/** Samples per stroked run: short runs stroke faster in a software rasteriser (as drawPath does). */
const CHUNK = 128;

/**
 * Draws each curve as a faint polyline, in order (the last on top), on a context carrying the world
 * transform of a view zoomed by `scale` (CSS px per world px), so widths and dashes stay constant on screen.
 * Leaves the context's state as it found it.
 */
export function drawCompareCurves(ctx: Ctx2D, curves: readonly CompareCurve[], scale: number): void {
  const px = 1 / scale;
  ctx.save();
  ctx.lineJoin = 'round';
  ctx.lineCap = 'round';
  for (const curve of curves) {
    const s = curve.samples;
    const n = s.length / 2;
    if (n < 2) continue;
    ctx.strokeStyle = curve.colour;
    ctx.lineWidth = curve.width * px;
    ctx.setLineDash(curve.dash.map((d) => d * px));
    // Runs share their end sample, so a dash pattern restarts at most once per CHUNK samples.
    for (let start = 0; start < n - 1; start += CHUNK) {
      const end = Math.min(n - 1, start + CHUNK);
      ctx.beginPath();
      ctx.moveTo(s[2 * start]!, s[2 * start + 1]!);
      for (let k = start + 1; k <= end; k++) ctx.lineTo(s[2 * k]!, s[2 * k + 1]!);
      ctx.stroke();
    }
  }
  ctx.restore();
}
