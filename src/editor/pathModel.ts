import { DEFAULT_SETTINGS, type Change, type PathDocument, type Settings } from '../document';
import { sameCurve, splineOptions } from '../path';
import { affectedSegments, createSpline, sampleSpline, type Spline } from '../spline';

/** A position on the path found by arc length (the shape of `ArcLength.at` in src/spline). */
export interface ArcPosition {
  x: number;
  y: number;
  angle: number;
  segment: number;
  u: number;
}

/** The arc-length table of a spline, as src/spline's `parameterize` makes it. */
export interface ArcTable {
  /** Total arc length, px. */
  readonly length: number;
  /** The point at arc distance s ∈ [0, length] (clamped); writes into `out` when given. */
  at(s: number, out?: ArcPosition): ArcPosition;
  /** Arc distance, px, from the start to (segment, u). */
  distanceAt(segment: number, u: number): number;
}

/** The arc-length functions the model calls (src/spline's `parameterize` and `reparameterize`). */
export interface Parameterizer {
  parameterize(spline: Spline, options: { method: Settings['arcMethod'] }): ArcTable;
  /** A new table for `spline` that reuses `prev` outside segments first … last (inclusive, may wrap). */
  reparameterize(prev: ArcTable, spline: Spline, first: number, last: number): ArcTable;
}

/** Timings of the last recompute, measured around the real calls, ms. */
export interface PathTimings {
  /** createSpline + sampling. */
  interpolationMs: number;
  /** parameterize / reparameterize. */
  parameterisationMs: number;
}

/**
 * The geometry derived from the document: the spline, its sampled polyline, its arc-length table and the
 * markers. `version` grows with every recompute, so caches (the static layer) know when to rebuild.
 */
export interface PathModel {
  readonly doc: PathDocument | null;
  readonly spline: Spline;
  /** The curve's polyline, world px, x/y interleaved: `grain` samples per segment, joints once. */
  readonly samples: Float64Array;
  /**
   * Marker positions, world px, x/y interleaved. With arc length on: M = density × segmentCount markers at
   * equal arc-length spacing L/M along the whole path, s_k = k·L/M, k = 0 … M on an open path (both ends),
   * k = 0 … M − 1 on a closed one (its end is its start); none for density 0. Off: `density` per segment at
   * u = j/density (j = 0 … density − 1), segment i's at [2·density·i, 2·density·(i + 1)). See `markersAlongPath`.
   */
  readonly markers: Float64Array;
  /** true: `markers` are spread along the whole path (arc length on), so a moved point may move all of them. */
  readonly markersAlongPath: boolean;
  readonly arc: ArcTable;
  readonly version: number;
  readonly timings: PathTimings;
  /** How the last recompute of a new document went: 'none' (geometry kept), 'partial' (some segments), 'full'. */
  readonly lastUpdate: 'none' | 'partial' | 'full';
  /**
   * Brings the geometry up to date with `doc`. A `point` change recomputes only the segments that point
   * affects. On an error (e.g. a RangeError from the math) it throws and keeps the previous state.
   */
  update(doc: PathDocument, change?: Change): void;
  /** The segments control point `index` of the current document shapes (inclusive; may wrap when closed). */
  affected(index: number): { first: number; last: number };
}

/** Creates the recompute pipeline; it starts with an empty path. */
export function createPathModel(arcs: Parameterizer): PathModel {
  let doc: PathDocument | null = null;
  let spline = createSpline([], { kind: 'cardinal' });
  let samples: Float64Array = new Float64Array(0);
  let markers: Float64Array = new Float64Array(0);
  let arc = arcs.parameterize(spline, { method: DEFAULT_SETTINGS.arcMethod });
  let markersAlongPath = DEFAULT_SETTINGS.arcLength;
  let version = 0;
  let lastUpdate: PathModel['lastUpdate'] = 'none';
  const timings: PathTimings = { interpolationMs: 0, parameterisationMs: 0 };
  const pos: ArcPosition = { x: 0, y: 0, angle: 0, segment: 0, u: 0 };

  /**
   * The markers (layout: see PathModel.markers), written into `out` when it has the right size. With arc
   * length off only segments first … last (may wrap) are rewritten when `out` already fits; with it on every
   * marker is recomputed (a moved point changes the total length, hence the spacing), by `at(s)` into one
   * reused record.
   */
  function computeMarkers(
    s: Settings,
    points: number,
    sp: Spline,
    table: ArcTable,
    out: Float64Array,
    first = 0,
    last = sp.segmentCount - 1,
  ): Float64Array {
    const closed = s.closed && points >= 3;
    const count = sp.segmentCount;
    const d = s.density;
    const total = d * count;
    const along = s.arcLength;
    const size = total === 0 ? 0 : 2 * (along && !closed ? total + 1 : total);
    let result = out;
    if (out.length !== size) {
      result = new Float64Array(size);
      first = 0;
      last = count - 1;
    }
    if (size === 0) return result;
    if (along) {
      const step = table.length / total;
      for (let k = 0, w = 0; w < size; k++) {
        // The last marker of an open path is its end exactly (k·step may round past or short of it).
        table.at(2 * k + 2 < size || closed ? k * step : table.length, pos);
        result[w++] = pos.x;
        result[w++] = pos.y;
      }
      return result;
    }
    const c = sp.coefficients;
    for (let r = first; r <= last; r++) {
      const i = r % count;
      let w = 2 * d * i;
      const o = 8 * i;
      for (let j = 0; j < d; j++) {
        const u = j / d;
        result[w++] = ((c[o]! * u + c[o + 1]!) * u + c[o + 2]!) * u + c[o + 3]!;
        result[w++] = ((c[o + 4]! * u + c[o + 5]!) * u + c[o + 6]!) * u + c[o + 7]!;
      }
    }
    return result;
  }

  function full(next: PathDocument): void {
    const s = next.settings;
    const t0 = performance.now();
    const sp = createSpline(next.points, splineOptions(s));
    const smp = sampleSpline(sp, s.grain);
    const t1 = performance.now();
    const table = arcs.parameterize(sp, { method: s.arcMethod });
    const t2 = performance.now();
    const mk = computeMarkers(s, next.points.length, sp, table, new Float64Array(0));
    spline = sp;
    samples = smp;
    arc = table;
    markers = mk;
    markersAlongPath = s.arcLength;
    timings.interpolationMs = t1 - t0;
    timings.parameterisationMs = t2 - t1;
    lastUpdate = 'full';
  }

  /** One point moved: new coefficients, then resample and re-measure only the affected segments. */
  function partial(next: PathDocument, index: number): void {
    const s = next.settings;
    const t0 = performance.now();
    const sp = createSpline(next.points, splineOptions(s));
    const range = affectedSegments(next.points.length, splineOptions(s), index);
    const t1 = performance.now();
    const table = range.last < range.first ? arc : arcs.reparameterize(arc, sp, range.first, range.last);
    const t2 = performance.now();
    // Written in place only now that nothing can throw any more.
    resample(sp, s.grain, range.first, range.last, samples);
    const t3 = performance.now();
    if (range.last >= range.first)
      markers = computeMarkers(s, next.points.length, sp, table, markers, range.first, range.last);
    spline = sp;
    arc = table;
    timings.interpolationMs = t1 - t0 + (t3 - t2);
    timings.parameterisationMs = t2 - t1;
    lastUpdate = 'partial';
  }

  return {
    get doc() {
      return doc;
    },
    get spline() {
      return spline;
    },
    get samples() {
      return samples;
    },
    get markers() {
      return markers;
    },
    get markersAlongPath() {
      return markersAlongPath;
    },
    get arc() {
      return arc;
    },
    get version() {
      return version;
    },
    get timings() {
      return timings;
    },
    get lastUpdate() {
      return lastUpdate;
    },
    affected(index) {
      if (doc === null || index < 0 || index >= doc.points.length) return { first: 0, last: -1 };
      return affectedSegments(doc.points.length, splineOptions(doc.settings), index);
    },
    update(next, change = { kind: 'all' }) {
      if (next === doc) return;
      const prev = doc;
      if (
        prev === null ||
        prev.points.length !== next.points.length ||
        !sameCurve(prev.settings, next.settings) ||
        prev.settings.grain !== next.settings.grain ||
        prev.settings.arcMethod !== next.settings.arcMethod
      ) {
        full(next);
      } else if (prev.points === next.points) {
        // Only settings that do not shape the curve changed: markers at most.
        const a = prev.settings,
          b = next.settings;
        if (a.density !== b.density || a.arcLength !== b.arcLength) {
          markers = computeMarkers(b, next.points.length, spline, arc, new Float64Array(0));
          markersAlongPath = b.arcLength;
        }
        lastUpdate = 'none';
      } else if (change.kind === 'point' && samplesFit(samples, spline, prev.settings.grain)) {
        partial(next, change.index);
      } else {
        full(next);
      }
      doc = next;
      version++;
    },
  };
}

function samplesFit(samples: Float64Array, spline: Spline, grain: number): boolean {
  return samples.length === (spline.segmentCount > 0 ? 2 * (spline.segmentCount * grain + 1) : 0);
}

/**
 * Rewrites, in place, the samples of segments first … last (inclusive; on a closed curve the run may wrap
 * past the last segment), with the same layout as sampleSpline.
 */
function resample(spline: Spline, grain: number, first: number, last: number, out: Float64Array): void {
  const count = spline.segmentCount;
  const c = spline.coefficients;
  for (let r = first; r <= last; r++) {
    const seg = r % count;
    const o = 8 * seg;
    const ax = c[o]!,
      bx = c[o + 1]!,
      cx = c[o + 2]!,
      dx = c[o + 3]!;
    const ay = c[o + 4]!,
      by = c[o + 5]!,
      cy = c[o + 6]!,
      dy = c[o + 7]!;
    let w = 2 * seg * grain;
    // Samples j = 0 … grain − 1 of the segment; the joint at j = grain is the next segment's start.
    for (let j = 0; j < grain; j++) {
      const u = j / grain;
      out[w++] = ((ax * u + bx) * u + cx) * u + dx;
      out[w++] = ((ay * u + by) * u + cy) * u + dy;
    }
    if (seg === count - 1) {
      out[w++] = ax + bx + cx + dx;
      out[w] = ay + by + cy + dy;
    }
  }
}
