import { describe, expect, it } from 'vitest';
import { createStore, EMPTY_DOCUMENT, type CommitOptions, type PathDocument } from '../../src/document';
import fc from 'fast-check';
import { AUTOSAVE_KEY, startAutosave } from '../../src/document/autosave';
import { deletePoint, insertPoint, movePoint } from '../../src/document/pointEdits';
import { serialize } from '../../src/document/schema';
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

  it('undo while one is pending cancels it, and the document stays; there is nothing to redo meanwhile', async () => {
    const { store, model } = setup();
    const small = serpentine(10);
    store.commit(small);
    const big = serpentine(25_000);
    store.commit(big);
    // The pending document would land past the history's end: Undo is enabled, Redo is not.
    expect([store.canUndo, store.canRedo]).toEqual([true, false]);
    expect(store.redo()).toBe(false);
    expect(store.pending).toBe(big);
    expect(store.undo()).toBe(true);
    expect(store.pending ?? null).toBeNull();
    expect(store.doc).toBe(small);
    await new Promise((r) => setTimeout(r, 300));
    expect(store.doc).toBe(small);
    expect(model.doc).toBe(small);
    // A second undo goes back from there.
    expect(store.undo()).toBe(true);
    expect(store.doc).toBe(EMPTY_DOCUMENT);
  });

  it('undo and redo of a moved point recompute the segments it shapes, even on a large path', async () => {
    const { store, model } = setup();
    const big = serpentine(25_000);
    store.commit(big);
    await landed(store, big);
    const same = (doc: PathDocument): void => {
      const reference = createPathModel(math, MODEL_PARTS);
      reference.update(doc);
      expect(differences(model.samples, reference.samples)).toBe(0);
      expect(differences(model.markers, reference.markers)).toBe(0);
      expect(model.arc.length).toBe(reference.arc.length);
    };
    // A drag: merged moves of point 12,345, one undo step.
    for (let k = 1; k <= 3; k++) {
      const edit = movePoint(store.doc, 12_345, { x: 100 + 7 * k, y: 50 + 3 * k });
      store.commit(edit.doc, { change: edit.change, merge: 'drag' });
    }
    store.endMerge();
    const moved = store.doc;
    expect(store.undo()).toBe(true);
    expect(store.pending ?? null).toBeNull();
    expect(store.doc).toBe(big);
    expect(model.lastUpdate).toBe('partial');
    same(big);
    expect(store.redo()).toBe(true);
    expect(store.doc).toBe(moved);
    expect(model.lastUpdate).toBe('partial');
    same(moved);
    // An insert or a delete changes the list: a full recompute, in steps on this path.
    const inserted = insertPoint(moved, 10, { x: 5, y: 5 }).doc;
    store.commit(inserted, { change: { kind: 'points' } });
    await landed(store, inserted);
    store.commit(deletePoint(inserted, 3).doc, { change: { kind: 'points' } });
    await new Promise((r) => setTimeout(r, 0));
    while (store.pending) await new Promise((r) => setTimeout(r, 5));
    store.undo();
    expect(store.pending).toBe(inserted);
    await landed(store, inserted);
    same(inserted);
  }, 60_000);

  it('a commit of the document a pending undo would land on is a commit of its own', async () => {
    const { store } = setup();
    const big = serpentine(25_000);
    const small = serpentine(10);
    store.commit(big);
    await landed(store, big);
    store.commit(small);
    store.undo();
    expect(store.pending).toBe(big);
    store.commit(big);
    await landed(store, big);
    // Committed after small, not undone to: small is one undo back, and there is nothing to redo.
    expect([store.peek(1), store.peek(2), store.canRedo]).toEqual([small, big, false]);
  });

  it('Undo and Redo are enabled as they count while an undo is pending', async () => {
    const { store } = setup();
    const big = serpentine(25_000);
    store.commit(big, { undoable: false });
    await landed(store, big);
    store.commit(serpentine(10));
    expect([store.canUndo, store.canRedo]).toEqual([true, false]);
    store.undo();
    expect(store.pending).toBe(big);
    // It would land at the history's start: nothing further to undo, and a redo would cancel it.
    expect([store.canUndo, store.canRedo]).toEqual([false, true]);
    await landed(store, big);
    expect([store.canUndo, store.canRedo]).toEqual([false, true]);
  });
});

describe('a merged run of large commits', () => {
  /** `doc` with tension `tension` (a settings change that recomputes the whole curve). */
  const withTension = (doc: PathDocument, tension: number): PathDocument => ({
    ...doc,
    settings: { ...doc.settings, tension },
  });

  /** A store holding a large document t0 (landed), and `t1`, when asked, its first "Tension" move, landed too. */
  async function largeRun(firstMove: boolean) {
    const { store, model } = setup();
    const t0 = serpentine(25_000);
    store.commit(t0);
    await landed(store, t0);
    const t1 = withTension(t0, 0.2);
    if (firstMove) {
      store.commit(t1, { merge: 'slider:tension' });
      await landed(store, t1);
    }
    return { store, model, t0, t1 };
  }

  it('ended while its last commit is pending, is one undo step and closed once that commit lands', async () => {
    // A slider held: the first move lands, the second is still computed when the slider is released.
    const { store, model, t0 } = await largeRun(true);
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

  it('undone while its last commit is pending, held or released, goes back to before the run in one undo', async () => {
    for (const released of [false, true]) {
      const { store, t0, t1 } = await largeRun(true);
      // The next value of the same run is still computed: it would join the run's step, not make one.
      store.commit(withTension(t0, 0.3), { merge: 'slider:tension' });
      if (released) store.endMerge();
      expect([store.canUndo, store.canRedo]).toEqual([true, false]);
      expect(store.undo()).toBe(true);
      // Back to before the run (recomputed in steps, t0 being large), not to its value before the last.
      expect(store.pending, `released: ${released}`).toBe(t0);
      await landed(store, t0);
      expect([store.peek(1), store.peek(-1), store.merging]).toEqual([EMPTY_DOCUMENT, t1, false]);
    }
  }, 60_000);

  it('ended before any of its commits landed, is closed once the last lands', async () => {
    const { store, t0, t1 } = await largeRun(false);
    store.commit(t1, { merge: 'slider:tension' });
    store.endMerge();
    await landed(store, t1);
    expect(store.merging).toBe(false);
    const t2 = withTension(t0, 0.3);
    store.commit(t2, { merge: 'slider:tension' });
    await landed(store, t2);
    expect([store.peek(1), store.peek(2)]).toEqual([t1, t0]);
  }, 60_000);
  it('ended while its last commit is pending, stays ended when another commit abandons that one', async () => {
    const { store, t0, t1 } = await largeRun(true);
    store.commit(withTension(t0, 0.3), { merge: 'slider:tension' });
    store.endMerge();
    // A new run of the same slider starts before the last move of the old one landed: a step of its own.
    const t4 = withTension(t0, 0.4);
    store.commit(t4, { merge: 'slider:tension' });
    await landed(store, t4);
    expect([store.peek(1), store.peek(2)]).toEqual([t1, t0]);
  }, 60_000);
});

describe('an undo whose steps throw', () => {
  it('leaves the store where it was, reports the error, and a later undo counts from the store again', async () => {
    const real = createPathModel(math, MODEL_PARTS);
    /** The document whose stepped recompute throws at its third step. */
    let failing: PathDocument | null = null;
    const model = new Proxy(real, {
      get(target, key, receiver) {
        if (key !== 'updateSteps') return Reflect.get(target, key, receiver) as unknown;
        return (next: PathDocument, change?: Parameters<typeof real.updateSteps>[1]) => {
          const steps = real.updateSteps(next, change);
          if (steps === null || next !== failing) return steps;
          return (function* () {
            steps.next();
            yield;
            steps.next();
            yield;
            throw new RangeError('refused at step 3');
          })();
        };
      },
    });
    const errors: unknown[] = [];
    const pending: (PathDocument | null)[] = [];
    const store = createPathStore(createStore(EMPTY_DOCUMENT), model, (e) => errors.push(e), {
      onPending: (doc) => pending.push(doc),
    });
    const big = serpentine(25_000);
    const other = serpentine(25_001);
    store.commit(big);
    await landed(store, big);
    store.commit(other);
    await landed(store, other);
    const small = serpentine(10);
    store.commit(small);
    const heard: PathDocument[] = [];
    store.subscribe((d) => heard.push(d));
    failing = other;
    // Two undos: the second (to big) abandons the first; then a redo brings the target back to other, which throws.
    expect(store.undo()).toBe(true);
    expect(store.undo()).toBe(true);
    expect(store.redo()).toBe(true);
    expect(store.pending).toBe(other);
    await new Promise((r) => setTimeout(r, 300));
    expect(errors.map((e) => (e as Error).message)).toEqual(['refused at step 3']);
    expect(store.pending ?? null).toBeNull();
    expect(pending.at(-1)).toBeNull();
    expect(heard).toEqual([]);
    expect(store.doc).toBe(small);
    expect(model.doc).toBe(small);
    expect([store.peek(1), store.peek(2), store.peek(-1)]).toEqual([other, big, null]);
    // The failed undo is not counted: the next one goes one step back from the store, to other, and lands.
    failing = null;
    expect(store.undo()).toBe(true);
    expect(store.pending).toBe(other);
    await landed(store, other);
    expect(model.doc).toBe(other);
    expect([store.peek(1), store.peek(-1)]).toEqual([big, small]);
  }, 60_000);
});

describe('any sequence of commits, undos, redos and merge ends, large documents among them', () => {
  /**
   * What the path store promises, kept with a plain store and the pending choice: a large document (not the
   * current one) waits for its steps; the last choice wins; an undo or redo counts from where a pending one
   * would land (an undo of a pending commit that would join the step in hand undoes that step); an endMerge while
   * a merged commit is pending ends its run once it has landed.
   */
  function reference(heavy: (doc: PathDocument) => boolean) {
    const base = createStore(EMPTY_DOCUMENT);
    type Pending =
      | { kind: 'commit'; doc: PathDocument; options: CommitOptions; ended: boolean }
      | { kind: 'travel'; doc: PathDocument; shift: number };
    let pending: Pending | null = null;
    const drop = (): void => {
      if (pending?.kind === 'commit' && pending.ended) base.endMerge();
      pending = null;
    };
    /** Steps back from the base's document to where the pending choice would land (−1: a commit, past the end). */
    const landing = (): number => (pending?.kind === 'commit' ? -1 : pending?.kind === 'travel' ? pending.shift : 0);
    /** The merge key of the base's last commit: while the base is merging, a commit with it joins that step. */
    let lastMerge: string | undefined;
    const commitBase = (doc: PathDocument, options: CommitOptions): void => {
      lastMerge = options.merge;
      base.commit(doc, options);
    };
    const travel = (by: number): boolean => {
      if (pending?.kind === 'commit') {
        if (by < 0) return false;
        // One that would join the base's step is undone with it.
        const merge = pending.options.merge;
        const joins =
          pending.options.undoable !== false &&
          merge !== undefined &&
          base.merging &&
          merge === lastMerge &&
          base.peek(1) !== null;
        drop();
        return joins ? travel(by) : by === 1 || travel(by - 1);
      }
      const shift = (pending?.kind === 'travel' ? pending.shift : 0) + by;
      const target = shift === 0 ? null : base.peek(shift);
      if (shift !== 0 && target === null) return false;
      drop();
      if (target === null) return true;
      if (heavy(target) && target !== base.doc) pending = { kind: 'travel', doc: target, shift };
      else base.travel(shift);
      return true;
    };
    return {
      base,
      get pending() {
        return pending?.doc ?? null;
      },
      get merging() {
        return base.merging && !(pending?.kind === 'commit' && pending.ended);
      },
      /** Whether an undo or a redo from where the pending choice lands has somewhere to go. */
      get canUndo() {
        return pending?.kind === 'commit' || base.peek(landing() + 1) !== null;
      },
      get canRedo() {
        return pending?.kind !== 'commit' && (landing() === 1 || base.peek(landing() - 1) !== null);
      },
      commit(doc: PathDocument, options: CommitOptions) {
        if (pending?.doc === doc && pending.kind === 'commit') return;
        drop();
        if (doc === base.doc) return;
        if (heavy(doc)) pending = { kind: 'commit', doc, options, ended: false };
        else commitBase(doc, options);
      },
      endMerge() {
        if (pending?.kind === 'commit' && pending.options.merge !== undefined) pending.ended = true;
        else base.endMerge();
      },
      undo: () => travel(1),
      redo: () => travel(-1),
      land() {
        const p = pending;
        pending = null;
        if (p?.kind === 'commit') {
          commitBase(p.doc, p.options);
          if (p.ended) base.endMerge();
        } else if (p?.kind === 'travel') {
          base.travel(p.shift);
        }
      },
    };
  }

  /** The whole history, oldest first, with the current document marked. */
  function history(store: { peek(steps: number): PathDocument | null }, names: Map<PathDocument, string>): string[] {
    const out: string[] = [];
    let k = 1;
    while (store.peek(k) !== null) k++;
    for (let s = k - 1; s >= 1; s--) out.push(names.get(store.peek(s)!)!);
    out.push(`[${names.get(store.peek(0)!)!}]`);
    for (let s = -1; store.peek(s) !== null; s--) out.push(names.get(store.peek(s)!)!);
    return out;
  }

  // Large by their samples (2,000 segments at grain 300: 600,000 samples), so cheap to recompute; each its own
  // points, so that any move between them is a full recompute.
  const large = [0, 1, 2].map((k) => {
    const doc = serpentine(2_001, 300);
    return { ...doc, points: doc.points.map((p) => ({ x: p.x + k, y: p.y })) };
  });
  const small = [0, 1, 2].map((k) => serpentine(10 + k));
  const docs = [...large, ...small];
  const names = new Map<PathDocument, string>([[EMPTY_DOCUMENT, 'empty']]);
  large.forEach((d, k) => names.set(d, `L${k}`));
  small.forEach((d, k) => names.set(d, `s${k}`));

  type Op =
    { op: 'commit'; doc: number; merge?: string; undoable: boolean } | { op: 'undo' | 'redo' | 'endMerge' | 'land' };
  const op: fc.Arbitrary<Op> = fc.oneof(
    {
      weight: 4,
      arbitrary: fc.record(
        {
          op: fc.constant('commit' as const),
          doc: fc.integer({ min: 0, max: docs.length - 1 }),
          merge: fc.constantFrom('a', 'b'),
          undoable: fc.boolean(),
        },
        { requiredKeys: ['op', 'doc', 'undoable'] },
      ),
    },
    { weight: 3, arbitrary: fc.constantFrom({ op: 'undo' as const }, { op: 'redo' as const }) },
    { weight: 1, arbitrary: fc.constant({ op: 'endMerge' as const }) },
    { weight: 2, arbitrary: fc.constant({ op: 'land' as const }) },
  );

  it('keeps the history, the pending document and the model as promised', async () => {
    const probe = createPathModel(math, MODEL_PARTS);
    const heavy = (doc: PathDocument): boolean => {
      probe.update(EMPTY_DOCUMENT);
      return probe.updateSteps(doc) !== null;
    };
    expect(large.every(heavy) && !small.some(heavy)).toBe(true);
    await fc.assert(
      fc.asyncProperty(fc.array(op, { minLength: 1, maxLength: 14 }), async (ops) => {
        const { store, model, errors } = setup();
        const ref = reference(heavy);
        const settle = async (): Promise<void> => {
          while (store.pending) await new Promise((r) => setTimeout(r, 2));
          ref.land();
        };
        for (const o of ops) {
          if (o.op === 'commit') {
            const options: CommitOptions = { undoable: o.undoable, ...(o.merge ? { merge: o.merge } : {}) };
            store.commit(docs[o.doc]!, options);
            ref.commit(docs[o.doc]!, options);
          } else if (o.op === 'undo' || o.op === 'redo') {
            expect(store[o.op]()).toBe(ref[o.op]());
          } else if (o.op === 'endMerge') {
            store.endMerge();
            ref.endMerge();
          } else {
            await settle();
            expect(model.doc ?? EMPTY_DOCUMENT).toBe(store.doc);
          }
          expect(history(store, names)).toEqual(history(ref.base, names));
          expect(store.pending ?? null).toBe(ref.pending);
          expect([store.canUndo, store.canRedo, store.merging]).toEqual([ref.canUndo, ref.canRedo, ref.merging]);
        }
        await settle();
        expect(history(store, names)).toEqual(history(ref.base, names));
        expect(model.doc ?? EMPTY_DOCUMENT).toBe(store.doc);
        expect(errors).toEqual([]);
      }),
      { seed: 11, numRuns: 400 },
    );
  }, 120_000);
});

describe('autosave of a path store with stepped undos', () => {
  it('saves the document an undo lands on, nothing while it is pending, and a merged run once it has ended', async () => {
    const { store } = setup();
    const data = new Map<string, string>();
    const storage = {
      getItem: (key: string) => data.get(key) ?? null,
      setItem: (key: string, value: string) => void data.set(key, value),
    };
    const saved = (): string | undefined => data.get(AUTOSAVE_KEY);
    const autosave = startAutosave(store, { getStorage: () => storage, onStatus: () => undefined, delayMs: 5 });
    const big = serpentine(25_000);
    store.commit(big);
    await landed(store, big);
    const moved = { ...big, settings: { ...big.settings, tension: 0.2 } };
    store.commit(moved, { merge: 'slider:tension' });
    store.endMerge();
    await landed(store, moved);
    // The run ended: saved after the short delay, not after MERGED_REST_MS.
    await new Promise((r) => setTimeout(r, 100));
    expect(saved()).toBe(serialize(moved));
    expect(store.undo()).toBe(true);
    autosave.flush();
    await new Promise((r) => setTimeout(r, 20));
    if (store.pending) expect(saved()).toBe(serialize(moved));
    while (store.pending) await new Promise((r) => setTimeout(r, 5));
    expect(store.doc).toBe(big);
    autosave.flush();
    expect(saved()).toBe(serialize(big));
    autosave.dispose();
  }, 60_000);
});
