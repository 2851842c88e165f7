import { describe, expect, it } from 'vitest';
import { addPoint, createStore, EMPTY_DOCUMENT, movePoint, setSettings, type PathDocument } from '../../src/document';
import { createPathModel, createPathStore } from '../../src/path';
import { MODEL_PARTS } from '../../src/path/modelParts';
import { FULL_MATH as math } from '../helpers/fullMath';

function setup(): {
  store: ReturnType<typeof createPathStore>;
  model: ReturnType<typeof createPathModel>;
  errors: unknown[];
} {
  const model = createPathModel(math, MODEL_PARTS);
  const errors: unknown[] = [];
  const store = createPathStore(createStore(EMPTY_DOCUMENT), model, (e) => errors.push(e));
  return { store, model, errors };
}

const withPoints = (doc: PathDocument, n: number): PathDocument => {
  let d = doc;
  for (let i = 0; i < n; i++) d = addPoint(d, { x: 40 * i, y: (i % 2) * 30 }).doc;
  return d;
};

describe('the path store', () => {
  it('recomputes the path before a commit lands, so every listener sees it current', () => {
    const { store, model } = setup();
    const seen: number[] = [];
    store.subscribe((doc) => seen.push(model.doc === doc ? model.spline.segmentCount : -1));
    store.commit(withPoints(store.doc, 4));
    expect(seen).toEqual([3]);
  });

  it('refuses a document the math rejects: the error is reported, nothing is committed', () => {
    const { store, model, errors } = setup();
    store.commit(withPoints(store.doc, 3));
    const before = store.doc;
    const version = model.version;
    const bad = { ...before, settings: { ...before.settings, grain: 0 } };
    store.commit(bad);
    expect(store.doc).toBe(before);
    expect(model.doc).toBe(before);
    expect(model.version).toBe(version);
    expect(errors).toHaveLength(1);
    expect(errors[0]).toBeInstanceOf(RangeError);
    expect(store.canUndo).toBe(true);
    store.undo();
    expect(store.doc).toBe(EMPTY_DOCUMENT);
  });

  it('undo and redo bring the path along', () => {
    const { store, model } = setup();
    store.commit(withPoints(store.doc, 5));
    store.commit(setSettings(store.doc, { closed: true }).doc);
    expect(model.spline.segmentCount).toBe(5);
    store.undo();
    expect(model.doc).toBe(store.doc);
    expect(model.spline.segmentCount).toBe(4);
    store.redo();
    expect(model.spline.segmentCount).toBe(5);
  });

  it('an undo and a redo of a moved point give the samples a full recompute gives, bit for bit, at any grain', () => {
    for (const grain of [3, 5, 7, 16]) {
      const { store, model } = setup();
      store.commit(setSettings(withPoints(store.doc, 12), { grain }).doc);
      const before = store.doc;
      const moved = movePoint(before, 6, { x: 250, y: -70 });
      store.commit(moved.doc, { change: moved.change });
      for (const [go, doc] of [
        [() => store.undo(), before],
        [() => store.redo(), moved.doc],
      ] as const) {
        expect(go()).toBe(true);
        expect(store.doc).toBe(doc);
        expect(model.lastUpdate).toBe('partial');
        const fresh = createPathModel(math, MODEL_PARTS);
        fresh.update(doc);
        expect(model.samples.length).toBe(fresh.samples.length);
        const differ = model.samples.filter((v, i) => v !== fresh.samples[i]).length;
        expect(differ, `grain ${grain}: samples that differ`).toBe(0);
      }
    }
  });
});
