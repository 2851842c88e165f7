import type { Change, PathDocument, Settings } from '../document';
import { affectedSegments, createSpline, sampleSpline, type Spline, type SplineOptions } from '../spline';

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
  /** Marker positions, world px, x/y interleaved. */
  readonly markers: Float64Array;
  readonly arc: ArcTable;
  readonly version: number;
  readonly timings: PathTimings;
  /** How the last recompute went: 'none' (nothing to do), 'partial' (some segments), 'full'. */
  readonly lastUpdate: 'none' | 'partial' | 'full';
  /**
   * Brings the geometry up to date with `doc`. A `point` change recomputes only the segments that point
   * affects. On an error (e.g. a RangeError from the math) it throws and keeps the previous state.
   */
  update(doc: PathDocument, change?: Change): void;
}

const splineOptions = (s: Settings): SplineOptions => ({
  kind: s.kind,
  tension: s.tension,
  closed: s.closed,
  ends: s.ends,
});

const sameShape = (a: Settings, b: Settings): boolean =>
  a.kind === b.kind && a.tension === b.tension && a.closed === b.closed && a.ends === b.ends;

/** Creates the recompute pipeline; it starts with an empty path. */
export function createPathModel(arcs: Parameterizer): PathModel {
  let doc: PathDocument | null = null;
  let spline = createSpline([], { kind: 'cardinal' });
  let samples: Float64Array = new Float64Array(0);
  let markers: Float64Array = new Float64Array(0);
  let arc = arcs.parameterize(spline, { method: 'simpson' });
  let version = 0;
  let lastUpdate: PathModel['lastUpdate'] = 'none';
  const timings: PathTimings = { interpolationMs: 0, parameterisationMs: 0 };
  const pos: ArcPosition = { x: 0, y: 0, angle: 0, segment: 0, u: 0 };

  function computeMarkers(s: Settings, sp: Spline, table: ArcTable, out: Float64Array): Float64Array {
    const count = s.density * sp.segmentCount;
    const result = out.length === 2 * count ? out : new Float64Array(2 * count);
    if (count === 0) return result;
    if (s.arcLength) {
      // Equal arc-length spacing: where the car is at equal time steps at constant speed.
      const step = table.length / count;
      for (let k = 0; k < count; k++) {
        table.at(k * step, pos);
        result[2 * k] = pos.x;
        result[2 * k + 1] = pos.y;
      }
    } else {
      // Equal steps of the spline parameter u: they bunch where the curve is slow.
      const c = sp.coefficients;
      let w = 0;
      for (let i = 0; i < sp.segmentCount; i++) {
        const o = 8 * i;
        for (let j = 0; j < s.density; j++) {
          const u = j / s.density;
          result[w++] = ((c[o]! * u + c[o + 1]!) * u + c[o + 2]!) * u + c[o + 3]!;
          result[w++] = ((c[o + 4]! * u + c[o + 5]!) * u + c[o + 6]!) * u + c[o + 7]!;
        }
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
    const mk = computeMarkers(s, sp, table, new Float64Array(0));
    spline = sp;
    samples = smp;
    arc = table;
    markers = mk;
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
    markers = computeMarkers(s, sp, table, markers);
    spline = sp;
    arc = table;
    timings.interpolationMs = t1 - t0 + (t3 - t2);
    timings.parameterisationMs = t2 - t1;
    lastUpdate = 'partial';
  }

  return {
    get doc() { return doc; },
    get spline() { return spline; },
    get samples() { return samples; },
    get markers() { return markers; },
    get arc() { return arc; },
    get version() { return version; },
    get timings() { return timings; },
    get lastUpdate() { return lastUpdate; },
    update(next, change = { kind: 'all' }) {
      if (next === doc) {
        lastUpdate = 'none';
        return;
      }
      const prev = doc;
      if (prev === null || prev.points.length !== next.points.length || !sameShape(prev.settings, next.settings) || prev.settings.grain !== next.settings.grain || prev.settings.arcMethod !== next.settings.arcMethod) {
        full(next);
      } else if (prev.points === next.points) {
        // Only settings that do not shape the curve changed: markers at most.
        const a = prev.settings, b = next.settings;
        if (a.density !== b.density || a.arcLength !== b.arcLength) {
          markers = computeMarkers(b, spline, arc, markers);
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
    const ax = c[o]!, bx = c[o + 1]!, cx = c[o + 2]!, dx = c[o + 3]!;
    const ay = c[o + 4]!, by = c[o + 5]!, cy = c[o + 6]!, dy = c[o + 7]!;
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
