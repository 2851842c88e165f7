// Writing a long path's markers across tasks (the path model's parts, src/path/modelParts.ts).
import type { PathDocument, Settings } from '../document/types';
import { isClosed, sampleEqualDistances, type ArcLength, type Spline } from '../spline';
import { markerCoordinates } from './markerCoordinates';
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

/**
 * Every marker for `settings` (`size` coordinates) written into a new buffer by writeMarkersSteps, `perStep` at a
 * time; returns the buffer, or null as soon as `gone()` says the work is no longer wanted.
 */
export function* allMarkersSteps(
  settings: Settings,
  closed: boolean,
  spline: Spline,
  table: ArcLength,
  size: number,
  perStep: number,
  gone: () => boolean,
): Generator<void, Float64Array | null, void> {
  const out = new Float64Array(size);
  const writing = writeMarkersSteps(settings, closed, spline, table, out, perStep);
  while (!writing.next().done) {
    if (gone()) return null;
    yield;
  }
  return gone() ? null : out;
}

/**
 * When `next` differs from `prev` only in what sets its markers (density, arc length on or off) and has more
 * than `beyond` markers: all of them for `next` in steps (allMarkersSteps, never given up); else null.
 */
export function markersChangeSteps(
  prev: PathDocument | null,
  next: PathDocument,
  spline: Spline,
  table: ArcLength,
  beyond: number,
  perStep: number,
): Generator<void, Float64Array | null, void> | null {
  if (prev === null || prev.points !== next.points) return null;
  const a = prev.settings;
  const b = next.settings;
  if (a.density === b.density && a.arcLength === b.arcLength) return null;
  const closed = isClosed(next.points.length, b);
  const size = markerCoordinates(b, spline.segmentCount, closed);
  if (size / 2 <= beyond) return null;
  return allMarkersSteps(b, closed, spline, table, size, perStep, () => false);
}
