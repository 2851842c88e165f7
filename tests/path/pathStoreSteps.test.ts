import { describe, expect, it } from 'vitest';
import { createStore, EMPTY_DOCUMENT, type PathDocument } from '../../src/document';
import { createPathModel, createPathStore } from '../../src/path';
import { MODEL_PARTS } from '../../src/path/modelParts';
import { FULL_MATH as math } from '../helpers/fullMath';

/** A serpentine of `n` points, like a long drawn path. */
function serpentine(n: number, grain = 2, density = 1): PathDocument {
  const points = [];
  for (let i = 0; i < n; i++) {
    const row = Math.floor(i / 200);
    const k = i % 200;
    points.push({ x: 10 + (row % 2 === 0 ? k : 199 - k) * 6, y: 10 + row * 8 + (k % 2) * 3 });
  }
  return { points, settings: { ...EMPTY_DOCUMENT.settings, grain, density } };
}

function setup() {
  const model = createPathModel(math, MODEL_PARTS);
  const errors: unknown[] = [];
  const pending: (PathDocument | null)[] = [];
  const store = createPathStore(createStore(EMPTY_DOCUMENT), model, (e) => errors.push(e), {
    onPending: (doc) => pending.push(doc),
  });
  return { store, model, errors, pending };
}

/** Resolves once `store.doc` is `doc` (a stepped commit landed). */
function landed(store: ReturnType<typeof setup>['store'], doc: PathDocument): Promise<void> {
  return new Promise((resolve) => {
    const stop = store.subscribe((d) => {
      if (d !== doc) return;
      stop();
      resolve();
    });
  });
}

/** How many entries differ, or −1 when the lengths do. */
function differences(a: Float64Array, b: Float64Array): number {
  if (a.length !== b.length) return -1;
  let n = 0;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) n++;
  return n;
}

describe('a large document is recomputed in steps', () => {
  it('a small document still commits at once', () => {
    const { store, model } = setup();
    const doc = serpentine(100);
    store.commit(doc);
    expect(store.doc).toBe(doc);
    expect(store.pending ?? null).toBeNull();
    expect(model.doc).toBe(doc);
  });

  it('25,000 points land after the steps, with the geometry a one-step recompute gives', async () => {
    const { store, model, pending } = setup();
    const doc = serpentine(25_000);
    store.commit(doc);
    // Not current yet: the old document and geometry stay until the last step.
    expect(store.doc).toBe(EMPTY_DOCUMENT);
    expect(store.pending).toBe(doc);
    expect(model.doc).not.toBe(doc);
    await landed(store, doc);
    expect(pending).toEqual([doc, null]);
    expect(model.doc).toBe(doc);
    const reference = createPathModel(math, MODEL_PARTS);
    reference.update(doc);
    expect(model.arc.length).toBe(reference.arc.length);
    expect(differences(model.samples, reference.samples)).toBe(0);
    expect(differences(model.markers, reference.markers)).toBe(0);
    expect(model.markers.length).toBe(2 * (24_999 + 1));
  }, 60_000);

  it('the last choice wins: a commit while one is pending abandons it', async () => {
    const { store, model, pending } = setup();
    const big = serpentine(25_000);
    const small = serpentine(10);
    store.commit(big);
    store.commit(small);
    expect(store.doc).toBe(small);
    expect(store.pending ?? null).toBeNull();
    expect(pending).toEqual([big, null]);
    await new Promise((r) => setTimeout(r, 300));
    expect(store.doc).toBe(small);
    expect(model.doc).toBe(small);
  });

  it('an undo back to a large document is recomputed in steps, and the history moves when they end', async () => {
    const { store, model, pending } = setup();
    const big = serpentine(25_000);
    store.commit(big);
    await landed(store, big);
    const small = serpentine(10);
    store.commit(small);
    const heard: PathDocument[] = [];
    store.subscribe((d) => heard.push(d));
    expect(store.undo()).toBe(true);
    // Not undone yet: the small document and its geometry stay until the last step.
    expect(store.doc).toBe(small);
    expect(store.pending).toBe(big);
    expect(model.doc).toBe(small);
    await landed(store, big);
    expect(heard).toEqual([big]);
    expect(pending).toEqual([big, null, big, null]);
    expect(model.doc).toBe(big);
    const reference = createPathModel(math, MODEL_PARTS);
    reference.update(big);
    expect(differences(model.samples, reference.samples)).toBe(0);
    expect(differences(model.markers, reference.markers)).toBe(0);
    // And a redo forward to the small one is at once.
    expect(store.redo()).toBe(true);
    expect(store.doc).toBe(small);
    expect(model.doc).toBe(small);
  }, 60_000);

  it('undos and redos while an undo is pending count from where it would land', async () => {
    const { store, model } = setup();
    const big = serpentine(25_000);
    const small = serpentine(10);
    const other = serpentine(12);
    store.commit(small);
    store.commit(big);
    await landed(store, big);
    store.commit(other);
    store.commit(serpentine(14));
    // Two undos: the first is cheap (other), so only the second, to big, waits for its steps.
    expect(store.undo()).toBe(true);
    expect(store.doc).toBe(other);
    expect(store.undo()).toBe(true);
    expect(store.pending).toBe(big);
    // A third goes two steps back from `other`, to small, at once: the pending undo is dropped.
    expect(store.undo()).toBe(true);
    expect(store.pending ?? null).toBeNull();
    expect(store.doc).toBe(small);
    expect(model.doc).toBe(small);
    // Redo to big waits again; an undo meanwhile returns to where the store is, with nothing to recompute.
    expect(store.redo()).toBe(true);
    expect(store.pending).toBe(big);
    expect(store.undo()).toBe(true);
    expect(store.pending ?? null).toBeNull();
    expect(store.doc).toBe(small);
    await new Promise((r) => setTimeout(r, 300));
    expect(store.doc).toBe(small);
    expect(model.doc).toBe(small);
    // Two redos while the first is pending land on other, two steps ahead, in one move.
    expect(store.redo()).toBe(true);
    expect(store.pending).toBe(big);
    expect(store.redo()).toBe(true);
    expect(store.pending ?? null).toBeNull();
    expect(store.doc).toBe(other);
    expect(model.doc).toBe(other);
  }, 60_000);

  it('an undo beyond the history while one is pending is refused, and the pending one goes on', async () => {
    const { store, model } = setup();
    const big = serpentine(25_000);
    const small = serpentine(10);
    store.commit(big, { undoable: false });
    await landed(store, big);
    store.commit(small);
    expect(store.undo()).toBe(true);
    expect(store.pending).toBe(big);
    expect(store.undo()).toBe(false);
    expect(store.pending).toBe(big);
    await landed(store, big);
    expect(model.doc).toBe(big);
    expect(store.canUndo).toBe(false);
  }, 60_000);

  it('undo while one is pending abandons it too', async () => {
    const { store } = setup();
    const small = serpentine(10);
    store.commit(small);
    store.commit(serpentine(25_000));
    store.undo();
    expect(store.doc).toBe(EMPTY_DOCUMENT);
    await new Promise((r) => setTimeout(r, 300));
    expect(store.doc).toBe(EMPTY_DOCUMENT);
  });
});

describe('a merged run of large commits', () => {
  /** `doc` with tension `tension` (a settings change that recomputes the whole curve). */
  const withTension = (doc: PathDocument, tension: number): PathDocument => ({
    ...doc,
    settings: { ...doc.settings, tension },
  });

  it('ended while its last commit is pending, is one undo step and closed once that commit lands', async () => {
    const { store, model } = setup();
    const t0 = serpentine(25_000);
    store.commit(t0);
    await landed(store, t0);
    // A slider held: the first move lands, the second is still computed when the slider is released.
    const t1 = withTension(t0, 0.2);
    store.commit(t1, { merge: 'slider:tension' });
    await landed(store, t1);
    const t2 = withTension(t0, 0.3);
    store.commit(t2, { merge: 'slider:tension' });
    store.endMerge();
    expect(store.merging).toBe(false);
    await landed(store, t2);
    expect(store.merging).toBe(false);
    // The run is one step: one undo goes back to before it.
    expect(store.peek(1)).toBe(t0);
    // And the run stays ended: a later move of the same slider is a step of its own.
    const t3 = withTension(t0, 0.4);
    store.commit(t3, { merge: 'slider:tension' });
    await landed(store, t3);
    expect(store.peek(1)).toBe(t2);
    expect(model.doc).toBe(t3);
  }, 60_000);

  it('ended before any of its commits landed, is closed once the last lands', async () => {
    const { store } = setup();
    const t0 = serpentine(25_000);
    store.commit(t0);
    await landed(store, t0);
    const t1 = withTension(t0, 0.2);
    store.commit(t1, { merge: 'slider:tension' });
    store.endMerge();
    await landed(store, t1);
    expect(store.merging).toBe(false);
    const t2 = withTension(t0, 0.3);
    store.commit(t2, { merge: 'slider:tension' });
    await landed(store, t2);
    expect([store.peek(1), store.peek(2)]).toEqual([t1, t0]);
  }, 60_000);
});
