import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  createStore,
  deletePoint,
  insertPoint,
  movePoint,
  setPointTcb,
  setSettings,
  type PathDocument,
  type Settings,
} from '../../src/document';
import { DEFAULT_SETTINGS } from '../../src/document/types';
import { createPathModel, createPathStore, type PathModel } from '../../src/path';
import { MODEL_PARTS } from '../../src/path/modelParts';
import { ARC_METHODS, ENDS, SPLINE_KINDS } from '../../src/spline/types';
import { FULL_MATH as math } from '../helpers/fullMath';

type Op =
  | { t: 'move'; i: number; x: number; y: number; merge: boolean }
  | { t: 'tcb'; i: number; key: 'tension' | 'continuity' | 'bias'; v: number | null }
  | { t: 'settings'; patch: Partial<Settings>; undoable: boolean }
  | { t: 'insert'; i: number }
  | { t: 'delete'; i: number }
  | { t: 'end' }
  | { t: 'travel'; by: number };

const coord = fc.integer({ min: -300, max: 300 });
/** One setting at a time, those that shape the curve, its sampling and its markers among them. */
const patch: fc.Arbitrary<Partial<Settings>> = fc.oneof(
  fc.record({ kind: fc.constantFrom(...SPLINE_KINDS) }),
  fc.record({ closed: fc.boolean() }),
  fc.record({ ends: fc.constantFrom(...ENDS) }),
  fc.record({ arcLength: fc.boolean() }),
  fc.record({ density: fc.integer({ min: 0, max: 4 }) }),
  fc.record({ grain: fc.integer({ min: 1, max: 7 }) }),
  fc.record({ tension: fc.constantFrom(0, 0.5, 1.5) }),
  fc.record({ alpha: fc.constantFrom(0, 0.5, 1) }),
  fc.record({ kbTension: fc.constantFrom(-1, 0, 1), kbBias: fc.constantFrom(-1, 0, 1) }),
  fc.record({ kbContinuity: fc.constantFrom(-1, 0, 0.5) }),
  fc.record({ arcMethod: fc.constantFrom(...ARC_METHODS) }),
  fc.record({ speed: fc.constantFrom(100, 300) }),
);
const op: fc.Arbitrary<Op> = fc.oneof(
  {
    weight: 4,
    arbitrary: fc.record({ t: fc.constant('move' as const), i: fc.nat(), x: coord, y: coord, merge: fc.boolean() }),
  },
  {
    weight: 2,
    arbitrary: fc.record({
      t: fc.constant('tcb' as const),
      i: fc.nat(),
      key: fc.constantFrom('tension' as const, 'continuity' as const, 'bias' as const),
      v: fc.option(fc.constantFrom(-1, -0.5, 1)),
    }),
  },
  { weight: 2, arbitrary: fc.record({ t: fc.constant('settings' as const), patch, undoable: fc.boolean() }) },
  { weight: 1, arbitrary: fc.record({ t: fc.constant('insert' as const), i: fc.nat() }) },
  { weight: 1, arbitrary: fc.record({ t: fc.constant('delete' as const), i: fc.nat() }) },
  { weight: 1, arbitrary: fc.record({ t: fc.constant('end' as const) }) },
  { weight: 5, arbitrary: fc.record({ t: fc.constant('travel' as const), by: fc.constantFrom(1, -1, 2, -2, 3) }) },
);
const start = fc.record({
  points: fc.array(fc.record({ x: coord, y: coord }), { minLength: 1, maxLength: 9 }),
  kind: fc.constantFrom(...SPLINE_KINDS),
  closed: fc.boolean(),
  ends: fc.constantFrom(...ENDS),
  arcLength: fc.boolean(),
  density: fc.integer({ min: 0, max: 3 }),
  grain: fc.integer({ min: 1, max: 7 }),
});

/** Entries of `a` and `b` that differ (NaN equal to NaN), or −1 when the lengths do. */
function differences(a: ArrayLike<number>, b: ArrayLike<number>): number {
  if (a.length !== b.length) return -1;
  let n = 0;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i] && !(Number.isNaN(a[i]) && Number.isNaN(b[i]))) n++;
  return n;
}

/** Asserts that `model` holds, bit for bit, the geometry a fresh model's full recompute of its document gives. */
function expectFullRecompute(model: PathModel, what: string): void {
  const fresh = createPathModel(math, MODEL_PARTS);
  fresh.update(model.doc!);
  expect(differences(model.spline.coefficients, fresh.spline.coefficients), `${what}: coefficients`).toBe(0);
  expect(differences(model.samples, fresh.samples), `${what}: samples`).toBe(0);
  expect(differences(model.markers, fresh.markers), `${what}: markers`).toBe(0);
  expect(model.markerRuns, `${what}: deferred markers`).toBeNull();
  expect(model.markersAlongPath).toBe(fresh.markersAlongPath);
  expect(model.arc.length, `${what}: length`).toBe(fresh.arc.length);
  if (fresh.spline.segmentCount === 0) return;
  for (let k = 0; k <= 8; k++) {
    const s = (k / 8) * fresh.arc.length;
    expect(model.arc.at(s), `${what}: at ${s}`).toEqual(fresh.arc.at(s));
  }
}

describe('a path store through any history of edits, undos and redos', () => {
  it('holds the geometry a full recompute of its document gives, bit for bit, after each', () => {
    fc.assert(
      fc.property(start, fc.array(op, { minLength: 1, maxLength: 30 }), fc.boolean(), (init, ops, withParts) => {
        const { points, ...settings } = init;
        const doc: PathDocument = { points, settings: { ...DEFAULT_SETTINGS, ...settings } };
        const model = createPathModel(math, withParts ? MODEL_PARTS : null);
        const errors: unknown[] = [];
        const store = createPathStore(createStore(doc), model, (e) => errors.push(e));
        model.update(doc);
        for (const o of ops) {
          const d = store.doc;
          const n = d.points.length;
          if (o.t === 'move') {
            const e = movePoint(d, o.i % n, { x: o.x, y: o.y });
            store.commit(e.doc, { change: e.change, merge: o.merge ? 'drag' : undefined });
          } else if (o.t === 'tcb') {
            const e = setPointTcb(d, o.i % n, { [o.key]: o.v });
            store.commit(e.doc, { change: e.change });
          } else if (o.t === 'settings') {
            const e = setSettings(d, o.patch);
            store.commit(e.doc, { change: e.change, undoable: o.undoable });
          } else if (o.t === 'insert') {
            const e = insertPoint(d, o.i % (n + 1), { x: 7, y: 9 });
            store.commit(e.doc, { change: e.change });
          } else if (o.t === 'delete') {
            if (n > 1) store.commit(deletePoint(d, o.i % n).doc, { change: { kind: 'points' } });
          } else if (o.t === 'end') {
            store.endMerge();
          } else {
            store.travel(o.by);
          }
          expect(store.pending ?? null).toBeNull();
          expect(model.doc).toBe(store.doc);
          expectFullRecompute(model, JSON.stringify(o));
        }
        expect(errors).toEqual([]);
      }),
      { seed: 1234, numRuns: 600 },
    );
  }, 30_000);
});
