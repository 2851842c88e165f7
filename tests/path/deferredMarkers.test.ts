import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { setSettings } from '../../src/document/edits';
import { movePoint } from '../../src/document/pointEdits';
import { EMPTY_DOCUMENT, type PathDocument } from '../../src/document/types';
import { createPathModel, type PathModel } from '../../src/path/pathModel';
import { markerRuns, markerStride, segmentMeets, type HiddenBox, type WorldRect } from '../../src/path/visibleMarkers';
import { createSpline, parameterize } from '../../src/spline';
import { expectClose } from '../helpers/close';
import { MODEL_PARTS } from '../../src/path/modelParts';
import { FULL_MATH as math } from '../helpers/fullMath';
import { serpentine } from '../helpers/serpentineDocument';

/** The markers a fresh model computes for `doc` in one full recompute. */
function fullMarkers(doc: PathDocument): Float64Array {
  const fresh = createPathModel(math, MODEL_PARTS);
  fresh.update(doc);
  return fresh.markers.slice();
}

const inRect = (x: number, y: number, r: WorldRect): boolean =>
  x >= r.left && x <= r.right && y >= r.top && y <= r.bottom;

/** Drags point `index` by (dx, dy) per move, `moves` times, as the path store does (deferMarkers). */
function drag(model: PathModel, doc: PathDocument, index: number, moves: number, dx: number, dy: number): PathDocument {
  let d = doc;
  for (let m = 1; m <= moves; m++) {
    const p = doc.points[index]!;
    const edit = movePoint(d, index, { x: p.x + m * dx, y: p.y + m * dy });
    model.update(edit.doc, edit.change, true);
    d = edit.doc;
  }
  return d;
}

/** A model of the 1,500-point serpentine with the viewport `rect`, point 700 dragged one move by (3, 5). */
function dragged700(rect: WorldRect): { model: PathModel; d: PathDocument } {
  const model = createPathModel(math, MODEL_PARTS);
  const doc = serpentine(1500);
  model.update(doc);
  model.setViewport(rect);
  return { model, d: drag(model, doc, 700, 1, 3, 5) };
}

/**
 * Every marker of the fresh full recompute that lies in `rect` (and is `needed`) is current in `model`
 * (inside its runs, within 1e-9 of the length), of those whose index is a multiple of its markerStride.
 * Returns how many markers are not in its runs.
 */
function expectViewportCurrent(
  model: PathModel,
  doc: PathDocument,
  rect: WorldRect,
  needed: (x: number, y: number) => boolean = () => true,
): number {
  const expected = fullMarkers(doc);
  const runs = model.markerRuns;
  expect(runs, 'markers deferred').not.toBeNull();
  const current = new Uint8Array(expected.length / 2);
  for (let p = 0; p < runs!.length; p += 2) current.fill(1, runs![p], runs![p + 1]);
  const tol = 1e-9 * model.arc.length;
  const stride = model.markerStride;
  let seen = 0;
  for (let k = 0; k < current.length; k++) {
    const x = expected[2 * k]!;
    const y = expected[2 * k + 1]!;
    if (k % stride !== 0) continue;
    if (current[k] === 1) {
      expect(Math.abs(model.markers[2 * k]! - x), `marker ${k}.x`).toBeLessThanOrEqual(tol);
      expect(Math.abs(model.markers[2 * k + 1]! - y), `marker ${k}.y`).toBeLessThanOrEqual(tol);
    } else if (inRect(x, y, rect) && needed(x, y)) {
      expect.fail(`marker ${k} at (${x}, ${y}) lies in the viewport but is not current`);
    }
    if (inRect(x, y, rect)) seen++;
  }
  expect(seen, 'markers in the viewport').toBeGreaterThan(0);
  return current.length - current.reduce((a, c) => a + c, 0);
}

describe('markers deferred during a drag', () => {
  it('with nothing deferred, a viewport or completing the markers changes nothing', () => {
    const model = createPathModel(math, MODEL_PARTS);
    expect(model.setViewport({ left: 0, top: 0, right: 10, bottom: 10 })).toBe(false);
    expect(model.completeMarkers()).toBe(false);
    model.update(serpentine(3));
    expect(model.setViewport({ left: 0, top: 0, right: 20, bottom: 10 })).toBe(false);
    expect(model.markerRuns).toBeNull();
  });

  it('a path of few markers is not deferred: every move rewrites them all', () => {
    const model = createPathModel(math, MODEL_PARTS);
    const doc = serpentine(200);
    model.update(doc);
    model.setViewport({ left: 0, top: 0, right: 50, bottom: 50 });
    const moved = drag(model, doc, 100, 3, 2, -1);
    expect(model.markerRuns).toBeNull();
    expect(model.markers).toEqual(fullMarkers(moved));
  });

  it('every marker in the viewport is current after each move, and completing them equals a full recompute', () => {
    for (const closed of [false, true]) {
      const model = createPathModel(math, MODEL_PARTS);
      const doc = serpentine(1500, { closed });
      model.update(doc);
      const rect = { left: 100, top: 200, right: 300, bottom: 330 };
      model.setViewport(rect);
      let d = doc;
      for (let round = 0; round < 3; round++) {
        d = drag(model, d, 700, 1, 3 + round, 5 - round);
        expectViewportCurrent(model, d, rect);
      }
      expect(model.markerRuns!.length, 'only some runs').toBeGreaterThan(0);
      expect(model.completeMarkers()).toBe(true);
      expect(model.markerRuns).toBeNull();
      const expected = fullMarkers(d);
      const tol = 1e-9 * model.arc.length;
      expect(model.markers.length).toBe(expected.length);
      for (let i = 0; i < expected.length; i++) {
        expect(Math.abs(model.markers[i]! - expected[i]!), `closed ${closed}, coordinate ${i}`).toBeLessThanOrEqual(
          tol,
        );
      }
    }
  });

  it('a point dragged out of the viewport, the viewport moved or a closed path’s start in view keep the visible markers current', () => {
    const model = createPathModel(math, MODEL_PARTS);
    const doc = serpentine(1500, { closed: true });
    model.update(doc);
    // Around the start (and end) of the closed path, then elsewhere.
    const start = { left: -20, top: -20, right: 30, bottom: 30 };
    model.setViewport(start);
    const d = drag(model, doc, 1499, 4, -6, 9);
    expectViewportCurrent(model, d, start);
    const elsewhere = { left: 200, top: 600, right: 400, bottom: 800 };
    expect(model.setViewport(elsewhere)).toBe(true);
    expectViewportCurrent(model, d, elsewhere);
    expect(model.setViewport({ ...elsewhere })).toBe(false);
  });

  it('markers only where a hidden test says they are covered need not be current; completing them equals a full recompute', () => {
    const rect = { left: -50, top: -50, right: 600, bottom: 600 };
    const { model, d: first } = dragged700(rect);
    let d = first;
    const withoutHiding = expectViewportCurrent(model, d, rect);
    // Covered: a box wholly inside 100 … 300 × 100 … 400.
    const cover = { left: 100, top: 100, right: 300, bottom: 400 };
    const hidden = (l: number, t: number, r: number, b: number): boolean =>
      l >= cover.left && r <= cover.right && t >= cover.top && b <= cover.bottom;
    const outsideCover = (x: number, y: number): boolean => !inRect(x, y, cover);
    expect(model.setHidden(hidden)).toBe(true);
    expect(model.setHidden(hidden)).toBe(false);
    const hiddenNow = expectViewportCurrent(model, d, rect, outsideCover);
    for (let round = 0; round < 3; round++) {
      d = drag(model, d, 720, 1, -4 + round, 2);
      expect(expectViewportCurrent(model, d, rect, outsideCover)).toBeGreaterThan(withoutHiding);
    }
    expect(hiddenNow, 'markers under the cover are left out').toBeGreaterThan(withoutHiding + 1000);
    // No test any more: every marker in the viewport is current again.
    expect(model.setHidden(null)).toBe(true);
    expectViewportCurrent(model, d, rect);
    expect(model.setHidden(hidden)).toBe(true);
    expect(model.completeMarkers()).toBe(true);
    const expected = fullMarkers(d);
    for (let i = 0; i < expected.length; i++) expectClose(model.markers[i]!, expected[i]!, 1e-9, `coordinate ${i}`);
  });

  it('a new viewport or hidden test writes only the markers that were not current already', () => {
    const rect = { left: -50, top: -50, right: 600, bottom: 600 };
    const { model, d } = dragged700(rect);
    /** Runs `change` with every marker coordinate set to NaN first; returns how many it wrote, the rest put back. */
    const written = (change: () => boolean): number => {
      const m = model.markers;
      const before = m.slice();
      m.fill(NaN);
      expect(change()).toBe(true);
      let n = 0;
      for (let i = 0; i < m.length; i += 2) {
        if (Number.isNaN(m[i]!)) {
          m[i] = before[i]!;
          m[i + 1] = before[i + 1]!;
        } else n++;
      }
      return n;
    };
    const current = (): number => {
      const r = model.markerRuns!;
      let n = 0;
      for (let i = 0; i < r.length; i += 2) n += r[i + 1]! - r[i]!;
      return n;
    };
    const cover = { left: 100, top: 100, right: 300, bottom: 400 };
    const hidden = (l: number, t: number, r: number, b: number): boolean =>
      l >= cover.left && r <= cover.right && t >= cover.top && b <= cover.bottom;
    // Hiding more leaves fewer markers to keep current: none is written.
    expect(written(() => model.setHidden(hidden))).toBe(0);
    // Hiding nothing again writes those under the cover only, and every marker in the viewport is current.
    const before = current();
    const again = written(() => model.setHidden(null));
    expect(again).toBe(current() - before);
    expect(again).toBeGreaterThan(1000);
    expectViewportCurrent(model, d, rect);
    // A smaller viewport inside it needs no marker written; one shifted from there, its markers outside it.
    const corner = { left: -50, top: -50, right: 200, bottom: 200 };
    expect(written(() => model.setViewport(corner))).toBe(0);
    expectViewportCurrent(model, d, corner);
    const shifted = { left: 100, top: 100, right: 350, bottom: 350 };
    const moved = written(() => model.setViewport(shifted));
    expect(moved).toBeGreaterThan(0);
    expect(moved).toBeLessThan(current());
    expectViewportCurrent(model, d, shifted);
  });

  it('a move of another point refreshes every flag: what the point moved before covered may show now', () => {
    // What hides markers: point j's stamp (a square of half-side 16), not counting the moving point and its
    // three neighbours on either side, as the points layer's test does.
    const layerFor = (doc: PathDocument, j: number): HiddenBox => {
      const pts = doc.points;
      const meets = (p: { x: number; y: number }, l: number, t: number, r: number, b: number) =>
        p.x + 16 >= l && p.x - 16 <= r && p.y + 16 >= t && p.y - 16 <= b;
      return (l, t, r, b, moving) => {
        for (let d = -3; moving >= 0 && d <= 3; d++) {
          const p = pts[moving + d];
          if (p && meets(p, l, t, r, b)) return false;
        }
        const c = pts[j]!;
        return l >= c.x - 16 && r <= c.x + 16 && t >= c.y - 16 && b <= c.y + 16;
      };
    };
    const model = createPathModel(math, MODEL_PARTS);
    const doc0 = serpentine(1500);
    model.update(doc0);
    const rect = { left: -100, top: -100, right: 1000, bottom: 1000 };
    model.setViewport(rect);
    // Point j dragged onto row 8, the layer drawn with it there; then point i far away moves.
    const j = 300;
    const orig = doc0.points[j]!;
    const e1 = movePoint(doc0, j, { x: orig.x, y: 121 });
    model.update(e1.doc, e1.change, true);
    model.completeMarkers();
    model.setHidden(layerFor(e1.doc, j));
    const pi = e1.doc.points[1000]!;
    const e2 = movePoint(e1.doc, 1000, { x: pi.x + 3, y: pi.y + 2 });
    model.update(e2.doc, e2.change, true);
    expect(model.setHidden(layerFor(e2.doc, j))).toBe(true);
    expect(model.completeMarkers()).toBe(true);
    // Point j back where it was: the markers its stamp covered on row 8 show again and must be current.
    const e3 = movePoint(e2.doc, j, orig);
    model.update(e3.doc, e3.change, true);
    const stamp = { left: orig.x - 16, top: 121 - 16, right: orig.x + 16, bottom: 121 + 16 };
    expectViewportCurrent(model, e3.doc, rect, (x, y) => inRect(x, y, stamp));
  });

  it('without a viewport every marker stays current', () => {
    const model = createPathModel(math, MODEL_PARTS);
    const doc = serpentine(1500);
    model.update(doc);
    const d = drag(model, doc, 10, 2, 4, 4);
    const runs = model.markerRuns;
    expect(runs).not.toBeNull();
    expect([...runs!]).toEqual([0, model.markers.length / 2]);
    const expected = fullMarkers(d);
    for (let i = 0; i < expected.length; i++) expectClose(model.markers[i]!, expected[i]!, 1e-9, `coordinate ${i}`);
  });

  it('any later update without deferral brings every marker up to date', () => {
    for (const next of ['settings', 'move'] as const) {
      const model = createPathModel(math, MODEL_PARTS);
      const doc = serpentine(1500);
      model.update(doc);
      model.setViewport({ left: 0, top: 0, right: 60, bottom: 60 });
      let d = drag(model, doc, 30, 2, 5, 0);
      expect(model.markerRuns).not.toBeNull();
      if (next === 'settings') {
        const edit = setSettings(d, { showPolygon: !d.settings.showPolygon });
        model.update(edit.doc, edit.change);
        d = edit.doc;
      } else {
        const edit = movePoint(d, 31, { x: 1, y: 2 });
        model.update(edit.doc, edit.change);
        d = edit.doc;
      }
      expect(model.markerRuns, next).toBeNull();
      expect(model.markers, next).toEqual(fullMarkers(d));
    }
  });
});

describe('segmentMeets (exact bounding box of a cubic segment)', () => {
  it('a rectangle away from the segment misses it; one around any of its points meets it', () => {
    fc.assert(
      fc.property(
        fc.array(
          fc.record({
            x: fc.double({ min: -100, max: 100, noNaN: true }),
            y: fc.double({ min: -100, max: 100, noNaN: true }),
          }),
          {
            minLength: 4,
            maxLength: 4,
          },
        ),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (points, u) => {
          const spline = createSpline(points, { kind: 'cardinal', tension: -1 });
          for (let i = 0; i < spline.segmentCount; i++) {
            const p = spline.point(i, u);
            const tiny = 1e-9 * (1 + Math.abs(p.x) + Math.abs(p.y));
            const around = { left: p.x - tiny, right: p.x + tiny, top: p.y - tiny, bottom: p.y + tiny };
            expect(segmentMeets(spline.coefficients, i, around)).toBe(true);
            // Just beyond the segment's largest x (sampled, then refined by ternary search): missed, so the box
            // is exact (to 1e-9), not merely bounding.
            let best = 0;
            for (let k = 1; k <= 1000; k++) if (spline.point(i, k / 1000).x > spline.point(i, best / 1000).x) best = k;
            let lo = Math.max(0, best - 1) / 1000;
            let hi = Math.min(1000, best + 1) / 1000;
            for (let it = 0; it < 200; it++) {
              const a = lo + (hi - lo) / 3;
              const b = hi - (hi - lo) / 3;
              if (spline.point(i, a).x < spline.point(i, b).x) lo = a;
              else hi = b;
            }
            const maxX = Math.max(spline.point(i, lo).x, spline.point(i, best / 1000).x);
            const beyond = { left: maxX + 1e-9 * (1 + Math.abs(maxX)), right: maxX + 10, top: -1e9, bottom: 1e9 };
            expect(segmentMeets(spline.coefficients, i, beyond)).toBe(false);
          }
        },
      ),
      { numRuns: 200, seed: 15 },
    );
  });
});

describe('markerRuns', () => {
  it('no flagged segment gives no run; all flagged gives every marker', () => {
    const spline = createSpline(
      [
        { x: 0, y: 0 },
        { x: 100, y: 0 },
        { x: 100, y: 100 },
      ],
      { kind: 'cardinal' },
    );
    const table = parameterize(spline);
    const runs = new Int32Array(8);
    expect(markerRuns(new Uint8Array(2), table, table.length / 8, 9, false, runs)).toBe(0);
    expect(markerRuns(new Uint8Array([1, 1]), table, table.length / 8, 9, false, runs)).toBe(1);
    expect([...runs.subarray(0, 2)]).toEqual([0, 9]);
    // A closed path's last segment ends at marker 0.
    expect(markerRuns(new Uint8Array([0, 1]), table, table.length / 8, 8, true, runs)).toBe(2);
    expect(runs[0]).toBe(0);
    expect(runs[1]).toBe(1);
  });
});

describe('completing deferred markers in steps', () => {
  /** 25,000 points: a full recompute of it runs in steps (over 20,000 segments). */
  const big = (): PathDocument => {
    const points = [];
    for (let i = 0; i < 25_000; i++) points.push({ x: (i % 200) * 6, y: Math.floor(i / 200) * 8 + (i % 2) * 3 });
    return { points, settings: { ...EMPTY_DOCUMENT.settings, grain: 2, density: 1 } };
  };

  it('a small path has no steps; a large one, run to the end, equals the stepped full recompute exactly', () => {
    const small = createPathModel(math, MODEL_PARTS);
    small.update(serpentine(1500));
    small.setViewport({ left: 0, top: 0, right: 50, bottom: 50 });
    drag(small, serpentine(1500), 5, 1, 1, 1);
    expect(small.completeMarkersSteps()).toBeNull();

    const model = createPathModel(math, MODEL_PARTS);
    const doc = big();
    model.update(doc);
    model.setViewport({ left: 0, top: 0, right: 300, bottom: 300 });
    const d = drag(model, doc, 100, 3, 2, 2);
    const before = model.markers;
    const steps = model.completeMarkersSteps()!;
    let r = steps.next();
    let yields = 0;
    while (!r.done) {
      // The model is as it was until the last step.
      expect(model.markers).toBe(before);
      expect(model.markerRuns).not.toBeNull();
      yields++;
      r = steps.next();
    }
    expect(r.value).toBe(true);
    expect(yields).toBeGreaterThan(1);
    expect(model.markerRuns).toBeNull();
    const fresh = createPathModel(math, MODEL_PARTS);
    const job = fresh.updateSteps(d)!;
    while (!job.next().done);
    expect(model.markers).toEqual(fresh.markers);
  });

  it('ends without effect when the model moves on to another document', () => {
    const model = createPathModel(math, MODEL_PARTS);
    const doc = big();
    model.update(doc);
    model.setViewport({ left: 0, top: 0, right: 300, bottom: 300 });
    const d = drag(model, doc, 100, 2, 2, 2);
    const steps = model.completeMarkersSteps()!;
    steps.next();
    const edit = movePoint(d, 100, { x: 0, y: 0 });
    model.update(edit.doc, edit.change, true);
    const runs = model.markerRuns;
    let r = steps.next();
    while (!r.done) r = steps.next();
    expect(r.value).toBe(false);
    expect(model.markerRuns).toBe(runs);
  });
});

describe('markers deferred by a press (deferFor)', () => {
  const rect: WorldRect = { left: 100, top: 100, right: 260, bottom: 220 };

  it('keeps every marker where it is and counts as current only those in the viewport; completing them writes nothing', () => {
    const model = createPathModel(math, MODEL_PARTS);
    const doc = serpentine(1500);
    model.update(doc);
    model.setViewport(rect);
    const before = model.markers.slice();
    expect(model.deferFor(700)).toBe(true);
    expect(model.markers).toEqual(before);
    const left = expectViewportCurrent(model, doc, rect);
    // Far fewer than all: the viewport shows a corner of the path.
    expect(left).toBeGreaterThan(before.length / 4);
    // Deferred already: a second press does nothing.
    expect(model.deferFor(700)).toBe(false);
    expect(model.completeMarkers()).toBe(true);
    expect(model.markerRuns).toBeNull();
    expect(model.markers).toEqual(before);
  });

  it('the moves after it keep the viewport current, and completing them then equals a full recompute', () => {
    const model = createPathModel(math, MODEL_PARTS);
    const doc = serpentine(1500);
    model.update(doc);
    model.setViewport(rect);
    model.deferFor(700);
    const moved = drag(model, doc, 700, 3, 3, 5);
    expectViewportCurrent(model, moved, rect);
    expect(model.completeMarkers()).toBe(true);
    const expected = fullMarkers(moved);
    expect(model.markers.length).toBe(expected.length);
    const tol = 1e-9 * model.arc.length;
    for (let i = 0; i < expected.length; i++)
      expect(Math.abs(model.markers[i]! - expected[i]!)).toBeLessThanOrEqual(tol);
  });

  it('is not taken on a path of few markers along it, nor with arc length off', () => {
    const model = createPathModel(math, MODEL_PARTS);
    model.update(serpentine(200));
    model.setViewport(rect);
    expect(model.deferFor(100)).toBe(false);
    model.update(serpentine(1500, { arcLength: false }));
    expect(model.deferFor(700)).toBe(false);
    expect(model.markerRuns).toBeNull();
  });
});

describe('markers deferred at a stride (setViewport’s near)', () => {
  const rect: WorldRect = { left: 100, top: 100, right: 260, bottom: 220 };
  /** The markers' spacing along the 1,500-point serpentine (density 4), world px. */
  const spacing = (model: PathModel) => model.arc.length / (4 * model.spline.segmentCount);

  it('writes every stride-th marker, the markers between within `near` of it, at the stride markerStride gives', () => {
    const model = createPathModel(math, MODEL_PARTS);
    const doc = serpentine(1500);
    model.update(doc);
    const near = 10;
    model.setViewport(rect, near);
    expect(model.markerStride, 'nothing deferred').toBe(1);
    const moved = drag(model, doc, 700, 2, 3, 5);
    const stride = model.markerStride;
    expect(stride).toBe(markerStride(near, spacing(model)));
    expect(stride).toBeGreaterThan(2);
    const all = expectViewportCurrent(model, moved, rect);
    expect(all).toBeGreaterThan(0);
    // Not every marker in the runs was written: those between the strides still hold where they were.
    const full = fullMarkers(moved);
    const runs = model.markerRuns!;
    let stale = 0;
    for (let p = 0; p < runs.length; p += 2) {
      for (let k = runs[p]!; k < runs[p + 1]!; k++) {
        if (k % stride !== 0 && Math.abs(model.markers[2 * k]! - full[2 * k]!) > 1e-6) stale++;
        // The markers up to the next current one lie within `near` of the current one before them.
        const base = k - (k % stride);
        const d = Math.hypot(full[2 * k]! - full[2 * base]!, full[2 * k + 1]! - full[2 * base + 1]!);
        expect(d, `marker ${k} from ${base}`).toBeLessThan(near);
      }
    }
    expect(stale).toBeGreaterThan(0);
    expect(model.completeMarkers()).toBe(true);
    expect(model.markerStride).toBe(1);
    const tol = 1e-9 * model.arc.length;
    for (let i = 0; i < full.length; i++) expect(Math.abs(model.markers[i]! - full[i]!)).toBeLessThanOrEqual(tol);
  });

  it('a new near rewrites the runs at its stride: all of them unless it is a multiple of the one written', () => {
    for (const wider of [(s: number) => 2 * s, (s: number) => s + 1]) {
      const model = createPathModel(math, MODEL_PARTS);
      const doc = serpentine(1500);
      model.update(doc);
      model.setViewport(rect, 7);
      const moved = drag(model, doc, 700, 1, 3, 5);
      const stride = model.markerStride;
      expect(stride).toBeGreaterThan(1);
      const step = spacing(model);
      // A near for exactly the wider stride.
      const next = wider(stride);
      expect(model.setViewport(rect, next * step - step / 2)).toBe(true);
      expect(model.markerStride).toBe(next);
      expectViewportCurrent(model, moved, rect);
      // And back to every marker.
      expect(model.setViewport(rect, 0)).toBe(true);
      expect(model.markerStride).toBe(1);
      expectViewportCurrent(model, moved, rect);
    }
  });

  it('a press keeps every marker, at the stride, and completing them writes nothing', () => {
    const model = createPathModel(math, MODEL_PARTS);
    const doc = serpentine(1500);
    model.update(doc);
    model.setViewport(rect, 10);
    const before = model.markers.slice();
    expect(model.deferFor(700)).toBe(true);
    expect(model.markerStride).toBeGreaterThan(1);
    expect(model.markers).toEqual(before);
    expectViewportCurrent(model, doc, rect);
    expect(model.completeMarkers()).toBe(true);
    expect(model.markers).toEqual(before);
  });
});

describe('markerStride', () => {
  it('the fewest markers apart that leaves every marker between within near of the one before', () => {
    expect(markerStride(0, 1)).toBe(1);
    expect(markerStride(1, 0)).toBe(1);
    expect(markerStride(0.5, 1)).toBe(1);
    expect(markerStride(1, 1)).toBe(1);
    expect(markerStride(1.01, 1)).toBe(2);
    expect(markerStride(3.33, 1)).toBe(4);
    fc.assert(
      fc.property(
        fc.double({ min: 1e-3, max: 1e3, noNaN: true }),
        fc.double({ min: 1e-3, max: 1e3, noNaN: true }),
        (near, step) => {
          const s = markerStride(near, step);
          expect(s).toBeGreaterThanOrEqual(1);
          expect((s - 1) * step).toBeLessThan(near);
          if (s > 1) expect(s * step).toBeGreaterThanOrEqual(near * (1 - 1e-12));
        },
      ),
    );
  });
});

describe('the runs deferred markers settled in (settledRuns)', () => {
  const rect: WorldRect = { left: 100, top: 100, right: 260, bottom: 220 };

  it('are the runs of the last move once the markers are complete, until the path, viewport or hidden test changes', () => {
    for (const change of ['path', 'viewport', 'hidden'] as const) {
      const model = createPathModel(math, MODEL_PARTS);
      const doc = serpentine(1500);
      model.update(doc);
      model.setViewport(rect);
      expect(model.settledRuns).toBeNull();
      const moved = drag(model, doc, 700, 2, 3, 5);
      const runs = model.markerRuns!.slice();
      expect(model.settledRuns, 'none while deferred').toBeNull();
      expect(model.completeMarkers()).toBe(true);
      expect(model.settledRuns).toEqual(runs);
      // Outside them every marker of the full recompute lies outside the viewport.
      const full = fullMarkers(moved);
      const inRuns = new Uint8Array(full.length / 2);
      for (let p = 0; p < runs.length; p += 2) inRuns.fill(1, runs[p], runs[p + 1]);
      for (let k = 0; k < inRuns.length; k++) {
        if (inRuns[k] === 0) expect(inRect(full[2 * k]!, full[2 * k + 1]!, rect), `marker ${k}`).toBe(false);
      }
      if (change === 'path') model.update(movePoint(moved, 10, { x: 1, y: 2 }).doc);
      else if (change === 'viewport') model.setViewport({ ...rect, left: rect.left - 1 });
      else model.setHidden(() => false);
      expect(model.settledRuns, change).toBeNull();
    }
  });

  it('a press alone settles in the runs the press counted as current', () => {
    const model = createPathModel(math, MODEL_PARTS);
    model.update(serpentine(1500));
    model.setViewport(rect);
    model.deferFor(700);
    const runs = model.markerRuns!.slice();
    expect(model.completeMarkers()).toBe(true);
    expect(model.settledRuns).toEqual(runs);
  });
});

describe('what a press needs, worked out ahead (prepareDeferral)', () => {
  const view: WorldRect = { left: -50, top: -50, right: 600, bottom: 600 };
  const cover: WorldRect = { left: 100, top: 100, right: 300, bottom: 400 };
  // Point 700 of the serpentine lies at (228, 255); its neighbours 697 … 703 within x 192 … 264, y 255 … 259.
  /** What a press on point 700 uncovers, and the rectangle that holds it and what its points' stamps reach. */
  const uncovered: WorldRect = { left: 150, top: 200, right: 310, bottom: 300 };
  const changed: WorldRect = { left: 140, top: 190, right: 320, bottom: 310 };
  /**
   * A points layer's test, counting its calls: a box wholly inside `cover` is hidden, but not one that meets
   * `open`, nor one within 16 px of the moving point or its three neighbours on either side.
   */
  const layer = (doc: PathDocument, open: WorldRect | null) => {
    const counted = { calls: 0 };
    const meets = (a: WorldRect, l: number, t: number, r: number, b: number) =>
      r >= a.left && l <= a.right && b >= a.top && t <= a.bottom;
    const test: HiddenBox = (l, t, r, b, moving) => {
      counted.calls++;
      for (let d = -3; moving >= 0 && d <= 3; d++) {
        const p = doc.points[moving + d];
        if (p && meets({ left: p.x - 16, top: p.y - 16, right: p.x + 16, bottom: p.y + 16 }, l, t, r, b)) return false;
      }
      if (open !== null && meets(open, l, t, r, b)) return false;
      return l >= cover.left && r <= cover.right && t >= cover.top && b <= cover.bottom;
    };
    return { test, counted };
  };
  /** A model of `doc` in `view` whose points layer is `hidden`. */
  const modelOf = (doc: PathDocument, hidden: HiddenBox): PathModel => {
    const model = createPathModel(math, MODEL_PARTS);
    model.update(doc);
    model.setViewport(view);
    model.setHidden(hidden);
    return model;
  };

  /** The runs of a press on point 700 of `model` are those a model that looks at every segment counts. */
  const expectFullLook = (model: PathModel, doc: PathDocument): void => {
    const reference = modelOf(doc, layer(doc, uncovered).test);
    reference.deferFor(700);
    expect(model.markerRuns).toEqual(reference.markerRuns);
  };

  it('a press then refreshes only what it uncovered, and counts the markers a full look counts', () => {
    const doc = serpentine(1500);
    const before = layer(doc, null);
    const model = modelOf(doc, before.test);
    expect(model.prepareDeferral(() => true)).toBe(true);
    const after = layer(doc, uncovered);
    model.setHidden(after.test, changed);
    expect(model.deferFor(700)).toBe(true);
    // Each segment's box tested once by a full look; the press tests those near the rectangle alone.
    expect(after.counted.calls).toBeGreaterThan(0);
    expect(after.counted.calls).toBeLessThan(300);
    const fresh = layer(doc, uncovered);
    const reference = modelOf(doc, fresh.test);
    expect(reference.deferFor(700)).toBe(true);
    expect(fresh.counted.calls).toBeGreaterThan(1000);
    expect(model.markerRuns).toEqual(reference.markerRuns);
    // What the press uncovered counts: without it, other markers would be current.
    const stale = modelOf(doc, layer(doc, null).test);
    stale.deferFor(700);
    expect(stale.markerRuns).not.toEqual(reference.markerRuns);
    expectViewportCurrent(model, doc, view, (x, y) => !inRect(x, y, cover) || inRect(x, y, uncovered));
  });

  it('works in blocks while there is time, and starts again when the viewport changes meanwhile', () => {
    const doc = serpentine(5000);
    const model = modelOf(doc, layer(doc, null).test);
    expect(model.prepareDeferral(() => false)).toBe(false);
    expect(model.prepareDeferral(() => false)).toBe(true);
    // Done: nothing left to do.
    expect(model.prepareDeferral(() => false)).toBe(true);
    const shifted = { left: 0, top: 0, right: 500, bottom: 500 };
    model.setViewport(shifted);
    expect(model.prepareDeferral(() => false)).toBe(false);
    // The viewport back: what the first block found for the shifted one does not count.
    model.setViewport(view);
    while (!model.prepareDeferral(() => false));
    const after = layer(doc, uncovered);
    model.setHidden(after.test, changed);
    model.deferFor(700);
    expect(after.counted.calls).toBeLessThan(300);
    expectFullLook(model, doc);
  });

  it('a hidden test changed without a rectangle, or a second change before a press, makes the press look at everything', () => {
    const doc = serpentine(1500);
    for (const second of [false, true]) {
      const model = modelOf(doc, layer(doc, null).test);
      model.prepareDeferral(() => true);
      const after = layer(doc, uncovered);
      if (second) {
        model.setHidden(layer(doc, null).test, changed);
        model.setHidden(after.test, changed);
      } else model.setHidden(after.test);
      model.deferFor(700);
      expect(after.counted.calls).toBeGreaterThan(1000);
      expectFullLook(model, doc);
    }
  });

  it('has nothing to do on a path of few markers, or while the markers are deferred', () => {
    const small = modelOf(serpentine(200), () => false);
    expect(small.prepareDeferral(() => true)).toBe(true);
    const doc = serpentine(1500);
    const model = modelOf(doc, layer(doc, null).test);
    model.deferFor(700);
    const runs = model.markerRuns!.slice();
    expect(model.prepareDeferral(() => true)).toBe(true);
    expect(model.markerRuns).toEqual(runs);
  });
});
