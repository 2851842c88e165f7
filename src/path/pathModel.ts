import { DEFAULT_SETTINGS, type Change, type PathDocument, type Settings } from '../document';
import {
  isClosed,
  type ArcLength,
  type ArcMethod,
  type Point,
  type sampleSpline,
  type SegmentRange,
  type Spline,
  type SplineOptions,
} from '../spline';
import { noSegmentsArc } from '../spline/noSegments';
import { splineFromCoefficients } from '../spline/splineFromCoefficients';
import { markerCoordinates } from './markerCoordinates';
import type { writeMarkers } from './markers';
import type { ModelParts } from './modelParts';
import type { DeferredMarkers, HiddenBox, WorldRect } from './visibleMarkers';
import { sameCurve, splineOptions } from './splineOptions';

/**
 * The functions the model derives a path's geometry with: src/spline's `createSpline` and `parameterize` (or
 * `createSplineWith` and `parameterizeWith` some of the kinds and methods), the sampling and the markers.
 * The model is given them (createPathModel, useParts) so that a bundle can load them after its first
 * frame; until then it holds the points only.
 */
export interface PathMath {
  createSpline(points: readonly Point[], options: SplineOptions): Spline;
  parameterize(spline: Spline, options: { method: ArcMethod }): ArcLength;
  readonly sampleSpline: typeof sampleSpline;
  readonly writeMarkers: typeof writeMarkers;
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
 * markers. `version` grows with every recompute (not with a change of settings that derive nothing), so
 * caches (the animation, its plots, the math view) know when to rebuild. Only src/path's store calls
 * `update`; everything else reads.
 */
export interface PathModel {
  readonly doc: PathDocument | null;
  readonly spline: Spline;
  /**
   * The curve's polyline, world px, x/y interleaved: `grain` samples per segment, joints once. A view of a
   * buffer the model reuses: it is rewritten by the next recompute, so read it, do not keep it.
   */
  readonly samples: Float64Array;
  /**
   * Marker positions, world px, x/y interleaved (layout: see writeMarkers in markers.ts): with arc length
   * on, spread at equal arc-length spacing along the whole path; off, `density` per segment at equal steps
   * of u. A reused buffer too. See `markersAlongPath`.
   */
  readonly markers: Float64Array;
  /** true: `markers` are spread along the whole path (arc length on), so a moved point may move all of them. */
  readonly markersAlongPath: boolean;
  /**
   * Null when every marker is current. During a drag of a long path (see `update`'s `deferMarkers`) only
   * the markers that can lie on the segments meeting the viewport are brought up to date on each move:
   * then the [from, to) pairs of marker indices that are current, ascending (the others hold older
   * positions and must not be drawn). A view that changes with the geometry: read it, do not keep it.
   */
  readonly markerRuns: Int32Array | null;
  /**
   * With `markerRuns`: of the markers in them, only those whose index is a multiple of this are current (the
   * viewport's `near` allows it: see setViewport); 1 otherwise.
   */
  readonly markerStride: number;
  /**
   * Once deferred markers were brought up to date, the runs they had been current in, until the path, the
   * viewport or the hidden test changes (null then, and while deferred): every marker outside them lies off the
   * viewport or where the hidden test hides it, so that a picture of the markers may leave the others out.
   */
  readonly settledRuns: Int32Array | null;
  readonly arc: ArcLength;
  readonly version: number;
  readonly timings: PathTimings;
  /** How the last recompute of a new document went: 'none' (geometry kept), 'partial' (some segments), 'full'. */
  readonly lastUpdate: 'none' | 'partial' | 'full';
  /** Whether the model has its parts (useParts, or createPathModel's `parts`). */
  readonly hasParts: boolean;
  /**
   * Whether the geometry is derived from the document. False while the model has neither math nor parts: it
   * then holds the document's points only (no segments, so no curve, samples or markers), and useParts
   * derives the rest.
   */
  readonly derived: boolean;
  /**
   * Brings the geometry up to date with `doc`. A `point` change recomputes only the segments that point
   * affects. On an error (e.g. a RangeError from the math) it throws and keeps the previous state. With
   * `deferMarkers` (one move of a drag), a `point` change on a path of more than DEFER_MARKERS markers
   * along the path rewrites only the markers in the viewport (see `markerRuns`); so does every `point`
   * change on a path of more than HEAVY_MARKERS of them, whose rewrite would hold the page (the caller then
   * completes them). `completeMarkers`, or a later update that is not a `point` change or (below
   * HEAVY_MARKERS) is one without `deferMarkers`, brings the rest up to date.
   */
  update(doc: PathDocument, change?: Change, deferMarkers?: boolean): void;
  /**
   * The part of the world the markers must be current in while they are deferred, world px (null: all of
   * it), and how close along the path markers may be and still not be told apart there (`near`, world px; 0:
   * none): then only every few markers are written, so that the markers a few to a pixel of a long path
   * zoomed out cost what the path's length on screen costs (see `markerStride`). Returns true when that
   * rewrote markers (`markerRuns` changed).
   */
  setViewport(rect: WorldRect | null, near?: number): boolean;
  /**
   * What a marker need not be current in while the markers are deferred, besides what is out of the
   * viewport: the boxes `hidden` calls hidden (null: none). A new test must be a new function. `changed`: a
   * world rectangle outside which the new test says what the one before said, which also holds every box
   * that what the next press's point (deferFor) and the points drawn live with it uncover reaches (the static
   * layer's press: StaticLayer.hiddenChanged); what was worked out for the test before is then kept outside
   * it. Returns true when that rewrote markers (`markerRuns` changed).
   */
  setHidden(hidden: HiddenBox | null, changed?: WorldRect | null): boolean;
  /**
   * Works out, while `more()` says there is time, what a press (deferFor) on a path with more than
   * DEFER_MARKERS markers along it needs of the viewport and the hidden test, so that the press itself costs
   * what changes near its point: true once done (or nothing to do), false when there is more.
   */
  prepareDeferral(more: () => boolean): boolean;
  /**
   * A press on point `index` of a path with more than DEFER_MARKERS markers along it, before it moves: the
   * markers stay as they are, and from now on `markerRuns` counts as current only those a move of that point
   * keeps current (in the viewport and not hidden: see `update`'s `deferMarkers`), so that what draws them
   * draws those alone, and the first move finds what it rewrites already worked out. Until a move, completing
   * them writes nothing. Returns true when that set `markerRuns`.
   */
  deferFor(index: number): boolean;
  /** Brings every deferred marker up to date, as a full recompute writes them; false when none was deferred. */
  completeMarkers(): boolean;
  /**
   * completeMarkers cut into steps of a few milliseconds, for a path whose full recompute runs in steps
   * (updateSteps), written as that recompute writes them into a buffer of their own until the last step
   * (so the model stays as it is meanwhile). It returns true when it brought the markers up to date, false
   * when the model moved on to another document meanwhile (it then stops at its next step, without effect).
   * Null when nothing is deferred or completeMarkers is cheap enough to run at once.
   */
  completeMarkersSteps(): Generator<void, boolean, void> | null;
  /**
   * The segments control point `index` of the current document shapes (inclusive; may wrap when closed).
   * None ({ first: 0, last: -1 }) until `useParts`: every change is then a full recompute.
   */
  affected(index: number): SegmentRange;
  /**
   * When bringing the geometry up to date with `doc` is a full recompute of a large path (see
   * HEAVY_SEGMENTS and friends below), or a rewrite of more than HEAVY_MARKERS markers for a new density or
   * arc length on or off, the same work cut into steps of a few milliseconds each: run
   * it to its end and the model is as `update(doc)` leaves it; stop early and the model is unchanged (the
   * steps write into buffers of their own until the last). Null when `update` is cheap enough to run at once.
   */
  updateSteps(doc: PathDocument, change?: Change): Generator<void, void, void> | null;
  /**
   * Installs what a moved point, a large path, every curve kind and every arc-length method need
   * (src/path/modelParts.ts). Until then every change is a full recompute in one task (the same geometry,
   * at a full recompute's cost; nothing is run in steps) with the model's math, if it has any. Returns true
   * when that derived the geometry of the current document (which the model held the points of only); the
   * caller then redraws. It throws as `update` does, and the model stays as it was.
   */
  useParts(parts: ModelParts): boolean;
}

/**
 * A full recompute beyond any of these is run in steps (updateSteps). From the README's `npm run bench`
 * figures (parameterize 0.3–0.7 ms per 1,000 segments, sampling about 0.15 ms per 64,000 samples, the
 * marker sweep about 0.35 ms per 1,000 markers under load), a path under all three recomputes in one task
 * of a few tens of ms, well under 200 ms even on a loaded machine.
 */
const HEAVY_SEGMENTS = 20_000;
const HEAVY_SAMPLES = 500_000;
const HEAVY_MARKERS = 100_000;
/** Work per step of a stepped recompute: segments measured, segments sampled, markers placed. */
const STEP_SEGMENTS = 2_000;
const STEP_SAMPLES = 100_000;
const STEP_MARKERS = 20_000;
/**
 * Markers along the path beyond this many are deferred during a drag (update's `deferMarkers`): all of them
 * move with each move (the spacing is the length over their count), at about 0.4 µs each.
 */
const DEFER_MARKERS = 5000;

/**
 * `buffer` when it can hold `length` numbers and is not far too large, else a new one with some room to
 * grow (a path that gains a point at a time does not reallocate at every click).
 */
function reuse(buffer: Float64Array, length: number): Float64Array {
  if (buffer.length >= length && buffer.length <= 4 * length + 1024) return buffer;
  return new Float64Array(Math.ceil(length * 1.25));
}

/** The spline of a path with no segments. */
const EMPTY_SPLINE = splineFromCoefficients(new Float64Array(0));

/**
 * Creates the recompute pipeline; it starts with an empty path. `math`: the functions it derives a path
 * with (null: it holds the points only until it has its parts). `parts`: what a moved point, a large path
 * and the kinds and methods `math` lacks need (MODEL_PARTS in modelParts.ts), now or later through
 * `useParts`.
 */
export function createPathModel(math: PathMath | null, parts: ModelParts | null = null): PathModel {
  let doc: PathDocument | null = null;
  let spline = EMPTY_SPLINE;
  /** The buffers behind `samples` and `markers`, grown when a path needs more and otherwise reused. */
  let sampleBuffer: Float64Array = new Float64Array(0);
  let markerBuffer: Float64Array = new Float64Array(0);
  let samples = sampleBuffer;
  let markers = markerBuffer;
  let arc = noSegmentsArc(DEFAULT_SETTINGS.arcMethod);
  let derived = math !== null || parts !== null;
  let markersAlongPath = DEFAULT_SETTINGS.arcLength;
  /** What deferring the markers keeps (see DeferredMarkers). */
  const deferred: DeferredMarkers = {
    viewport: null,
    near: 0,
    stride: 1,
    hidden: null,
    moving: -1,
    flags: new Uint8Array(0),
    flagsValid: false,
    runs: new Int32Array(0),
    kept: new Int32Array(0),
    fresh: new Int32Array(0),
  };
  let markerRunsView: Int32Array | null = null;
  let settledRuns: Int32Array | null = null;
  /** Whether the markers are deferred by a press alone (deferFor): all of them still hold their positions. */
  let pressedOnly = false;
  /** The one run [0, count) of every marker, for deferFor (rewritten per call). */
  const everyMarker = new Int32Array(2);
  let version = 0;
  let lastUpdate: PathModel['lastUpdate'] = 'none';
  const timings: PathTimings = { interpolationMs: 0, parameterisationMs: 0 };

  /** All the markers of `sp` for settings `s`, into the reused buffer. */
  function allMarkers(s: Settings, points: number, sp: Spline, table: ArcLength): void {
    const closed = isClosed(points, s);
    const size = markerCoordinates(s, sp.segmentCount, closed);
    markerBuffer = reuse(markerBuffer, size);
    markers = markerBuffer.subarray(0, size);
    // A spline with segments comes from the model's math.
    if (size > 0) (parts ?? math)!.writeMarkers(s, closed, sp, table, markers);
    markersAlongPath = s.arcLength;
    markerRunsView = null;
  }

  /** The deferred markers after a change of the viewport or of what hides them, the path unchanged. */
  function rewriteInView(): void {
    const s = doc!.settings;
    const closed = isClosed(doc!.points.length, s);
    // The runs current now were written at the stride before this call.
    markerRunsView = parts!.viewportMarkers(
      deferred,
      spline,
      arc,
      s.density,
      closed,
      markers,
      markerRunsView,
      0,
      -1,
      deferred.stride,
    );
  }

  function full(next: PathDocument): void {
    const steps = fullSteps(next, null);
    while (!steps.next().done);
  }

  /**
   * The full recompute, yielding between steps when given the `steps` parts (then into new buffers, so that
   * the model stays as it was until the last step); it sets the new state at its end.
   */
  function* fullSteps(next: PathDocument, steps: ModelParts | null): Generator<void, void, void> {
    const s = next.settings;
    const m = parts ?? math;
    if (m === null) {
      pointsOnly(s);
      return;
    }
    let t0 = performance.now();
    const sp = m.createSpline(next.points, splineOptions(s, next.points));
    let interpolation = performance.now() - t0;
    let parameterisation = 0;
    let table: ArcLength;
    if (steps) {
      const measuring = steps.parameterizeSteps(sp, { method: s.arcMethod }, STEP_SEGMENTS);
      for (;;) {
        t0 = performance.now();
        const r = measuring.next();
        parameterisation += performance.now() - t0;
        if (r.done) {
          table = r.value;
          break;
        }
        yield;
      }
    } else {
      t0 = performance.now();
      table = m.parameterize(sp, { method: s.arcMethod });
      parameterisation = performance.now() - t0;
    }
    // Written into the buffers only now that nothing can throw any more.
    const length = sp.segmentCount > 0 ? 2 * (sp.segmentCount * s.grain + 1) : 0;
    const closed = isClosed(next.points.length, s);
    const markerSize = markerCoordinates(s, sp.segmentCount, closed);
    let nextSamples: Float64Array;
    let nextMarkers: Float64Array;
    if (steps) {
      nextSamples = new Float64Array(length);
      const perStep = Math.max(1, Math.floor(STEP_SAMPLES / s.grain));
      for (let first = 0; first < sp.segmentCount; first += perStep) {
        yield;
        t0 = performance.now();
        steps.resample(sp, s.grain, first, Math.min(sp.segmentCount, first + perStep) - 1, nextSamples);
        interpolation += performance.now() - t0;
      }
      nextMarkers = new Float64Array(markerSize);
      yield* steps.writeMarkersSteps(s, closed, sp, table, nextMarkers, STEP_MARKERS);
      sampleBuffer = nextSamples;
      markerBuffer = nextMarkers;
    } else {
      t0 = performance.now();
      sampleBuffer = reuse(sampleBuffer, length);
      nextSamples = m.sampleSpline(sp, s.grain, sampleBuffer);
      interpolation += performance.now() - t0;
      markerBuffer = reuse(markerBuffer, markerSize);
      nextMarkers = markerBuffer.subarray(0, markerSize);
      m.writeMarkers(s, closed, sp, table, nextMarkers);
    }
    samples = nextSamples;
    markers = nextMarkers;
    markersAlongPath = s.arcLength;
    markerRunsView = null;
    settledRuns = null;
    deferred.flagsValid = false;
    spline = sp;
    arc = table;
    timings.interpolationMs = interpolation;
    timings.parameterisationMs = parameterisation;
    lastUpdate = 'full';
    deferred.moving = -1;
    derived = true;
  }

  /** The geometry of a path whose points the model holds without its math: no segments. */
  function pointsOnly(s: Settings): void {
    samples = sampleBuffer.subarray(0, 0);
    markers = markerBuffer.subarray(0, 0);
    markersAlongPath = s.arcLength;
    markerRunsView = null;
    settledRuns = null;
    deferred.flagsValid = false;
    spline = EMPTY_SPLINE;
    arc = noSegmentsArc(s.arcMethod);
    timings.interpolationMs = 0;
    timings.parameterisationMs = 0;
    lastUpdate = 'full';
    deferred.moving = -1;
    derived = false;
  }

  /** Derives the current document's geometry once the model has its parts (see useParts). */
  function deriveHeld(): boolean {
    if (derived) return false;
    if (doc === null) {
      // Nothing held: the next document is derived with the parts.
      derived = true;
      return false;
    }
    full(doc);
    version++;
    return true;
  }

  /** One point moved: new coefficients, then resample and re-measure only the affected segments. */
  function partial(p: ModelParts, next: PathDocument, index: number, deferMarkers: boolean): void {
    const s = next.settings;
    const t0 = performance.now();
    const options = splineOptions(s, next.points);
    const range = p.affectedSegments(next.points.length, options, index);
    // The previous spline and table are rewritten in place (the model is their only reader): a move of one
    // point of a long path then costs what its few segments cost, not copies of every segment's numbers.
    const sp = p.updateSpline(spline, next.points, options, range.first, range.last, true);
    const t1 = performance.now();
    const table = range.last < range.first ? arc : p.reparameterize(arc, sp, range.first, range.last, true);
    const t2 = performance.now();
    // Written in place only now that nothing can throw any more.
    p.resample(sp, s.grain, range.first, range.last, samples);
    const t3 = performance.now();
    const closed = isClosed(next.points.length, s);
    pressedOnly = false;
    // What the hidden test counts as hiding depends on the point moving: flags kept for another are stale.
    if (deferred.moving !== index) deferred.flagsValid = false;
    deferred.moving = index;
    const along = s.arcLength ? markers.length / 2 : 0;
    if ((deferMarkers && along > DEFER_MARKERS) || along > HEAVY_MARKERS) {
      markerRunsView = p.viewportMarkers(
        deferred,
        sp,
        table,
        s.density,
        closed,
        markers,
        null,
        range.first,
        range.last,
      );
    } else {
      if (range.last >= range.first || markerRunsView !== null) {
        p.writeMarkers(s, closed, sp, table, markers, range.first, range.last);
        markerRunsView = null;
      }
      // The segments that changed shape meet the viewport anew (an undo of a drag puts them back): flags kept
      // for a later drag must say so, or its runs leave out the markers on them.
      const { viewport } = deferred;
      if (deferred.flagsValid && viewport !== null && range.last >= range.first) {
        p.markVisibleSegments(sp, viewport, deferred.flags, range.first, range.last, deferred.hidden, index);
      }
    }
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
    get markerRuns() {
      return markerRunsView;
    },
    get settledRuns() {
      return markerRunsView ? null : settledRuns;
    },
    get markerStride() {
      return markerRunsView ? deferred.stride : 1;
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
    get hasParts() {
      return parts !== null;
    },
    get derived() {
      return derived;
    },
    affected(index) {
      if (parts === null || doc === null || index < 0 || index >= doc.points.length) return { first: 0, last: -1 };
      return parts.affectedSegments(doc.points.length, splineOptions(doc.settings, doc.points), index);
    },
    update(next, change = { kind: 'all' }, deferMarkers = false) {
      if (next === doc) return;
      settledRuns = null;
      const prev = doc;
      // Whether anything derived was recomputed: a change of display settings alone leaves the version, so
      // that what follows the geometry (the motion and its plots, the math view) is not redone for it.
      let recomputed = true;
      if (needsFull(next, change)) {
        full(next);
      } else if (prev !== null && prev.points === next.points) {
        // Only settings that do not shape the curve changed: markers at most.
        const a = prev.settings;
        const b = next.settings;
        if (
          a.density !== b.density ||
          a.arcLength !== b.arcLength ||
          (markerRunsView !== null && markers.length / 2 <= HEAVY_MARKERS)
        ) {
          allMarkers(b, next.points.length, spline, arc);
        } else {
          // Markers deferred on a long path stay so: the caller completes them in slices (see update).
          recomputed = false;
        }
        lastUpdate = 'none';
      } else if (change.kind === 'point' && parts !== null) {
        partial(parts, next, change.index, deferMarkers);
      }
      doc = next;
      if (recomputed) version++;
    },
    setViewport(rect, near = 0) {
      const viewport = deferred.viewport;
      if (
        near === deferred.near &&
        (rect === viewport ||
          (rect !== null &&
            viewport !== null &&
            rect.left === viewport.left &&
            rect.top === viewport.top &&
            rect.right === viewport.right &&
            rect.bottom === viewport.bottom))
      ) {
        return false;
      }
      deferred.near = near;
      deferred.viewport = rect;
      deferred.flagsValid = false;
      settledRuns = null;
      if (markerRunsView === null || doc === null || parts === null) return false;
      rewriteInView();
      return true;
    },
    setHidden(next, changed = null) {
      const before = deferred.hidden;
      if (next === before) return false;
      deferred.hidden = next;
      // The flags hold outside `changed`: while not deferred, for one change at a time, from a test (not none) that
      // they were worked out with.
      if (!changed || !before || markerRunsView !== null || deferred.stale) deferred.flagsValid = false;
      deferred.stale = changed;
      settledRuns = null;
      if (markerRunsView === null || doc === null || parts === null) return false;
      rewriteInView();
      return true;
    },
    deferFor(index) {
      const d = doc;
      if (d === null || !deferrable(d) || index < 0 || index >= d.points.length) return false;
      // Flags worked out with no point moving hold for this one outside what the press uncovered (setHidden's
      // `changed`, refreshed there), or anywhere when nothing hides markers.
      const kept = deferred.moving === -1 && (deferred.stale || deferred.hidden === null);
      if (deferred.moving !== index && !kept) deferred.flagsValid = false;
      deferred.moving = index;
      everyMarker[1] = markers.length / 2;
      const closed = isClosed(d.points.length, d.settings);
      markerRunsView = parts!.viewportMarkers(
        deferred,
        spline,
        arc,
        d.settings.density,
        closed,
        markers,
        everyMarker,
        0,
        -1,
      );
      pressedOnly = true;
      return true;
    },
    prepareDeferral(more) {
      return doc === null || !deferrable(doc) || parts!.prepareFlags(deferred, spline, version, more);
    },
    completeMarkersSteps() {
      const d = doc;
      const p = parts;
      if (markerRunsView === null || pressedOnly || d === null || p === null || !heavy(d)) return null;
      return markersInSteps(p, d.settings, isClosed(d.points.length, d.settings), markers.length, d);
    },
    completeMarkers() {
      if (markerRunsView === null || doc === null) return false;
      const runs = markerRunsView;
      if (!pressedOnly) allMarkers(doc.settings, doc.points.length, spline, arc);
      markerRunsView = runs;
      pressedOnly = false;
      settle();
      return true;
    },
    updateSteps(next, change = { kind: 'all' }) {
      const p = parts;
      if (p === null || next === doc) return null;
      if (!needsFull(next, change)) return markersSteps(p, next);
      if (!heavy(next)) return null;
      return (function* () {
        yield* fullSteps(next, p);
        doc = next;
        version++;
      })();
    },
    useParts(p) {
      const before = parts;
      parts = p;
      try {
        return deriveHeld();
      } catch (error) {
        parts = before;
        throw error;
      }
    },
  };

  /** A change of the markers alone to more than HEAVY_MARKERS of them, in steps (markersChangeSteps); else null. */
  function markersSteps(p: ModelParts, next: PathDocument): Generator<void, void, void> | null {
    const writing = p.markersChangeSteps(doc, next, spline, arc, HEAVY_MARKERS, STEP_MARKERS);
    return (
      writing &&
      (function* () {
        const out = (yield* writing)!;
        markerBuffer = out;
        markers = out;
        markersAlongPath = next.settings.arcLength;
        markerRunsView = null;
        settledRuns = null;
        lastUpdate = 'none';
        doc = next;
        version++;
      })()
    );
  }

  /**
   * Every marker of the current spline for settings `s`, `size` coordinates, written in steps into a buffer of
   * their own and then made current; with `still`, it stops without effect (false) once the model has moved
   * on from that document.
   */
  function* markersInSteps(
    p: ModelParts,
    s: Settings,
    closed: boolean,
    size: number,
    still: PathDocument | null,
  ): Generator<void, boolean, void> {
    const next = yield* p.allMarkersSteps(
      s,
      closed,
      spline,
      arc,
      size,
      STEP_MARKERS,
      () => still !== null && doc !== still,
    );
    if (next === null) return false;
    markerBuffer = next;
    markers = next;
    markersAlongPath = s.arcLength;
    settle();
    return true;
  }

  /** Whether a press on a point of `d` defers its markers (deferFor): they are many, along the path, all current. */
  function deferrable(d: PathDocument): boolean {
    return parts !== null && markerRunsView === null && d.settings.arcLength && markers.length / 2 > DEFER_MARKERS;
  }

  /** Every marker is current now: the runs they were deferred in are kept as settledRuns. */
  function settle(): void {
    settledRuns = markerRunsView && markerRunsView.slice();
    markerRunsView = null;
  }

  /** Whether a full recompute of `next` is run in steps (HEAVY_SEGMENTS and friends). */
  function heavy(next: PathDocument): boolean {
    const s = next.settings;
    const segments = Math.max(0, next.points.length - 1);
    return segments > HEAVY_SEGMENTS || segments * s.grain > HEAVY_SAMPLES || segments * s.density > HEAVY_MARKERS;
  }

  /** Whether bringing the model to `next` needs a full recompute (see update). */
  function needsFull(next: PathDocument, change: Change): boolean {
    const prev = doc;
    if (
      prev === null ||
      prev.points.length !== next.points.length ||
      !sameCurve(prev.settings, next.settings) ||
      prev.settings.grain !== next.settings.grain ||
      prev.settings.arcMethod !== next.settings.arcMethod
    ) {
      return true;
    }
    if (prev.points === next.points) return false;
    return !(
      parts !== null &&
      change.kind === 'point' &&
      samplesFit(samples, spline, prev.settings.grain) &&
      prev.settings.density === next.settings.density &&
      prev.settings.arcLength === next.settings.arcLength
    );
  }
}

function samplesFit(samples: Float64Array, spline: Spline, grain: number): boolean {
  return samples.length === (spline.segmentCount > 0 ? 2 * (spline.segmentCount * grain + 1) : 0);
}
