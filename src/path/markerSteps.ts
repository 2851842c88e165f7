// Writing a long path's markers across tasks (the path model's parts, src/path/modelParts.ts).
import type { Settings } from '../document/types';
import { sampleEqualDistances, type ArcLength, type Spline } from '../spline';
import { writeMarkers } from './markers';

/**
 * writeMarkers for a whole path in steps: about `perStep` markers (an integer ≥ 1), a yield, and so on, so
 * that a long path's markers can be written across tasks. The result equals writeMarkers'.
 */
export function* writeMarkersSteps(
  settings: Settings,
  closed: boolean,
  spline: Spline,
  table: ArcLength,
  out: Float64Array,
  perStep: number,
): Generator<void, void, void> {
  const total = out.length / 2;
  if (total === 0) return;
  const d = settings.density;
  if (settings.arcLength) {
    const step = table.length / (d * spline.segmentCount);
    for (let from = 0; from < total; from += perStep) {
      yield;
      const to = Math.min(total, from + perStep);
      sampleEqualDistances(table, step, to, out, !closed && to === total, from);
    }
    return;
  }
  const segments = Math.max(1, Math.floor(perStep / d));
  for (let first = 0; first < spline.segmentCount; first += segments) {
    yield;
    writeMarkers(settings, closed, spline, table, out, first, Math.min(spline.segmentCount, first + segments) - 1);
  }
}
