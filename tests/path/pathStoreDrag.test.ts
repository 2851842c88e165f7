import { describe, expect, it } from 'vitest';
import { createStore, EMPTY_DOCUMENT, movePoint, type PathDocument } from '../../src/document';
import { createPathModel, createPathStore } from '../../src/path';
import { MODEL_PARTS } from '../../src/path/modelParts';
import type { WorldRect } from '../../src/path/visibleMarkers';
import { FULL_MATH as math } from '../helpers/fullMath';

/** A serpentine of `n` points, 200 to a row. */
function serpentine(n: number): PathDocument {
  const points = [];
  for (let i = 0; i < n; i++) {
    const row = Math.floor(i / 200);
    const k = i % 200;
    points.push({ x: 10 + (row % 2 === 0 ? k : 199 - k) * 6, y: 10 + row * 8 + (k % 2) * 3 });
  }
  return { points, settings: { ...EMPTY_DOCUMENT.settings, grain: 2, density: 1 } };
}

/**
 * Point 50 dragged three moves (merged, as the editor commits a drag) with the viewport on the path's start,
 * so that the markers elsewhere are deferred; returns the document after the last move.
 */
function dragPoint50(
  store: ReturnType<typeof createPathStore>,
  model: ReturnType<typeof createPathModel>,
): PathDocument {
  model.setViewport({ left: 0, top: 0, right: 200, bottom: 200 });
  let d = store.doc;
  for (let m = 1; m <= 3; m++) {
    const edit = movePoint(d, 50, { x: 300 + m, y: 10 + m });
    store.commit(edit.doc, { change: edit.change, merge: 'drag' });
    d = edit.doc;
  }
  return d;
}

/** A path store over `model` that throws any error; `told` gets, each time it says every marker is current, whether they are. */
function tellingStore(model: ReturnType<typeof createPathModel>) {
  const told: boolean[] = [];
  const store = createPathStore(
    createStore(EMPTY_DOCUMENT),
    model,
    (e) => {
      throw e;
    },
    { onMarkersCurrent: () => told.push(model.markerRuns === null) },
  );
  return { store, told };
}

/** Runs tasks until `done` holds. */
const until = (done: () => boolean): Promise<void> =>
  new Promise((resolve) => {
    const wait = (): void => {
      if (done()) resolve();
      else setTimeout(wait, 5);
    };
    wait();
  });

/** The markers of a full recompute of `d` (in steps when it is large). */
function freshMarkers(d: PathDocument): { markers: Float64Array; length: number } {
  const fresh = createPathModel(math, MODEL_PARTS);
  const steps = fresh.updateSteps(d);
  if (steps) while (!steps.next().done);
  else fresh.update(d);
  return { markers: fresh.markers, length: fresh.arc.length };
}

describe('the path store during a drag', () => {
  it('merged point moves defer the markers; the end of the drag completes them and then tells the app', async () => {
    for (const n of [6000, 25_000]) {
      const model = createPathModel(math, MODEL_PARTS);
      const { store, told: ended } = tellingStore(model);
      const doc = serpentine(n);
      store.commit(doc);
      // A stepped load: wait for it to land.
      await until(() => store.doc === doc);
      const d = dragPoint50(store, model);
      expect(model.markerRuns, `${n}: deferred`).not.toBeNull();
      store.endMerge();
      if (n > 20_000) {
        // Completed in slices across tasks: not yet.
        expect(ended).toEqual([]);
        await until(() => ended.length > 0);
      }
      expect(ended, `${n}: told once, with every marker current`).toEqual([true]);
      const fresh = freshMarkers(d);
      const tol = 1e-9 * fresh.length;
      for (let i = 0; i < fresh.markers.length; i++) {
        expect(Math.abs(model.markers[i]! - fresh.markers[i]!), `${n}: coordinate ${i}`).toBeLessThanOrEqual(tol);
      }
    }
  }, 60_000);
});

describe('an undo back over a drag of a large path', () => {
  for (const when of ['during the drag', 'after it, its markers still being completed'] as const) {
    it(`pressed ${when} lands on the document before it, with every marker of that one`, async () => {
      const model = createPathModel(math, MODEL_PARTS);
      const errors: unknown[] = [];
      const store = createPathStore(createStore(EMPTY_DOCUMENT), model, (e) => errors.push(e));
      const before = serpentine(25_000);
      store.commit(before);
      await until(() => store.doc === before);
      const d = dragPoint50(store, model);
      expect(model.markerRuns).not.toBeNull();
      if (when === 'during the drag') {
        expect(store.undo()).toBe(true);
        store.endMerge();
      } else {
        store.endMerge();
        expect(store.undo()).toBe(true);
      }
      // One point moved back: the segments it shapes are recomputed at once, not the path in steps.
      expect(store.pending ?? null).toBeNull();
      expect(store.doc).toBe(before);
      expect(model.lastUpdate).toBe('partial');
      // Let a marker completion of the dragged document run out too.
      await new Promise((r) => setTimeout(r, 100));
      expect(store.doc).toBe(before);
      expect(model.doc).toBe(before);
      expect(model.markerRuns).toBeNull();
      expect(store.peek(-1)).toBe(d);
      const fresh = freshMarkers(before);
      expect(model.markers.length).toBe(fresh.markers.length);
      let differ = 0;
      for (let i = 0; i < fresh.markers.length; i++) if (model.markers[i] !== fresh.markers[i]) differ++;
      expect(differ).toBe(0);
      expect(errors).toEqual([]);
    }, 60_000);
  }
});

describe('a drag after an undo of another drag', () => {
  it('keeps every marker in the viewport current where the undone point came back to', () => {
    // A zigzag of 1,000 px strokes at density 64: 6,336 markers along the path, beyond the deferral budget.
    const points = Array.from({ length: 100 }, (_, i) => ({ x: 1000 * i, y: (i % 2) * 1000 }));
    const doc: PathDocument = { points, settings: { ...EMPTY_DOCUMENT.settings, density: 64 } };
    const model = createPathModel(math, MODEL_PARTS);
    const store = createPathStore(createStore(doc), model, (e) => {
      throw e;
    });
    model.update(doc);
    // The viewport: a square around the peak at point 11. Dragged below the line, none of the segments that
    // point shapes meets it; moved back by the undo, they pass through it again.
    const peak = points[11]!;
    const rect: WorldRect = { left: peak.x - 50, top: peak.y - 50, right: peak.x + 50, bottom: peak.y + 50 };
    model.setViewport(rect);
    for (let m = 1; m <= 3; m++) {
      const edit = movePoint(store.doc, 11, { x: peak.x + m, y: -1000 });
      store.commit(edit.doc, { change: edit.change, merge: 'drag' });
    }
    store.endMerge();
    expect(store.undo()).toBe(true);
    expect(model.lastUpdate).toBe('partial');
    // A drag of a point far from there, the viewport unchanged.
    for (let m = 1; m <= 2; m++) {
      const p = store.doc.points[80]!;
      const edit = movePoint(store.doc, 80, { x: p.x + 1, y: p.y + 1 });
      store.commit(edit.doc, { change: edit.change, merge: 'drag' });
    }
    const runs = model.markerRuns;
    expect(runs).not.toBeNull();
    const fresh = createPathModel(math, MODEL_PARTS);
    fresh.update(store.doc);
    const current = new Uint8Array(fresh.markers.length / 2);
    for (let r = 0; r < runs!.length; r += 2) current.fill(1, runs![r], runs![r + 1]);
    let inView = 0;
    for (let k = 0; k < current.length; k++) {
      const x = fresh.markers[2 * k]!;
      const y = fresh.markers[2 * k + 1]!;
      if (x < rect.left || x > rect.right || y < rect.top || y > rect.bottom) continue;
      inView++;
      expect(current[k], `marker ${k} at (${x}, ${y}) is in the viewport`).toBe(1);
      expect(model.markers[2 * k]).toBe(x);
      expect(model.markers[2 * k + 1]).toBe(y);
    }
    expect(inView).toBeGreaterThan(0);
  });
});

describe('a lone move of a point of a path with more than 100,000 markers along it', () => {
  it('defers the markers off screen and completes them in slices, for the move and for its undo', async () => {
    // 12,000 points at density 10: 119,991 markers, whose rewrite at once would hold the page.
    const doc: PathDocument = { ...serpentine(12_000), settings: { ...serpentine(1).settings, density: 10 } };
    const model = createPathModel(math, MODEL_PARTS);
    const { store, told } = tellingStore(model);
    store.commit(doc);
    await until(() => store.doc === doc);
    expect(model.markers.length / 2).toBe(119_991);
    model.setViewport({ left: 0, top: 0, right: 200, bottom: 200 });
    const edit = movePoint(doc, 50, { x: 320, y: 14 });
    store.commit(edit.doc, { change: edit.change });
    expect(model.lastUpdate).toBe('partial');
    expect(model.markerRuns, 'deferred after the move').not.toBeNull();
    expect(told).toEqual([]);
    await until(() => told.length >= 1);
    expect(told, 'told once, every marker current').toEqual([true]);
    const moved = freshMarkers(edit.doc).markers;
    const tol = 1e-9 * model.arc.length;
    for (let i = 0; i < moved.length; i++) expect(Math.abs(model.markers[i]! - moved[i]!)).toBeLessThanOrEqual(tol);
    expect(store.undo()).toBe(true);
    expect(store.doc).toBe(doc);
    expect(model.markerRuns, 'deferred after the undo').not.toBeNull();
    await until(() => told.length >= 2);
    expect(told).toEqual([true, true]);
    const back = freshMarkers(doc).markers;
    for (let i = 0; i < back.length; i++) expect(Math.abs(model.markers[i]! - back[i]!)).toBeLessThanOrEqual(tol);
  }, 60_000);

  it('on a path with fewer, rewrites them all at once', () => {
    const doc = serpentine(6000);
    const model = createPathModel(math, MODEL_PARTS);
    const { store, told } = tellingStore(model);
    store.commit(doc);
    model.setViewport({ left: 0, top: 0, right: 200, bottom: 200 });
    const edit = movePoint(doc, 50, { x: 320, y: 14 });
    store.commit(edit.doc, { change: edit.change });
    expect(model.lastUpdate).toBe('partial');
    expect(model.markerRuns).toBeNull();
    expect(told).toEqual([]);
  });
});

describe('the markers alone changing on a path of more than 100,000 of them', () => {
  it('a new density is written in steps, and a display setting keeps deferred markers for the store to complete', async () => {
    const doc: PathDocument = { ...serpentine(12_000), settings: { ...serpentine(1).settings, density: 10 } };
    const model = createPathModel(math, MODEL_PARTS);
    const { store, told } = tellingStore(model);
    store.commit(doc);
    await until(() => store.doc === doc);
    // Density 11: 131,990 markers, written across tasks; the document lands once they are.
    const denser: PathDocument = { ...doc, settings: { ...doc.settings, density: 11 } };
    store.commit(denser);
    expect(store.pending).toBe(denser);
    expect(store.doc).toBe(doc);
    await until(() => store.doc === denser);
    const expected = freshMarkers(denser);
    expect(model.markers.length).toBe(expected.markers.length);
    const tol = 1e-9 * expected.length;
    for (let i = 0; i < expected.markers.length; i++) {
      expect(Math.abs(model.markers[i]! - expected.markers[i]!)).toBeLessThanOrEqual(tol);
    }
    // A lone move defers them; the polygon hidden meanwhile leaves them deferred, and the store completes them.
    model.setViewport({ left: 0, top: 0, right: 200, bottom: 200 });
    const edit = movePoint(denser, 50, { x: 320, y: 14 });
    store.commit(edit.doc, { change: edit.change });
    expect(model.markerRuns).not.toBeNull();
    const plain: PathDocument = { ...edit.doc, settings: { ...edit.doc.settings, showPolygon: false } };
    store.commit(plain, { change: { kind: 'settings' } });
    expect(store.doc).toBe(plain);
    expect(model.markerRuns, 'still deferred').not.toBeNull();
    await until(() => model.markerRuns === null);
    expect(told.at(-1)).toBe(true);
    const moved = freshMarkers(plain);
    for (let i = 0; i < moved.markers.length; i++) {
      expect(Math.abs(model.markers[i]! - moved.markers[i]!)).toBeLessThanOrEqual(tol);
    }
  }, 60_000);
});
