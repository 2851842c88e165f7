import { describe, expect, it } from 'vitest';
import { setSettings } from '../../src/document/edits';
import { setPointTcb } from '../../src/document/pointEdits';
import { deletePoint, insertPoint, movePoint } from '../../src/document/pointEdits';
import { createStore } from '../../src/document/store';
import { EMPTY_DOCUMENT, type PathDocument } from '../../src/document/types';

const doc3: PathDocument = {
  ...EMPTY_DOCUMENT,
  points: [
    { x: 0, y: 0 },
    { x: 10, y: 5 },
    { x: 20, y: 0 },
  ],
};

describe('per-point Kochanek–Bartels overrides', () => {
  it('a bad index or a value out of [−1, 1] is a RangeError naming the field', () => {
    expect(() => setPointTcb(EMPTY_DOCUMENT, 0, { tension: 0.5 })).toThrow(RangeError);
    expect(() => setPointTcb(doc3, 1, { bias: 1.5 })).toThrow(/Point bias/);
    expect(() => setPointTcb(doc3, 1, { continuity: NaN })).toThrow(/Point continuity/);
  });

  it('sets one value, keeps the others, clears with null, and drops an empty override', () => {
    const a = setPointTcb(doc3, 1, { tension: 0.5 });
    expect(a.doc.points[1]).toEqual({ x: 10, y: 5, tcb: { tension: 0.5 } });
    expect(a.change).toEqual({ kind: 'point', index: 1 });
    const b = setPointTcb(a.doc, 1, { bias: -0.25 });
    expect(b.doc.points[1]).toEqual({ x: 10, y: 5, tcb: { tension: 0.5, bias: -0.25 } });
    const c = setPointTcb(b.doc, 1, { tension: null });
    expect(c.doc.points[1]).toEqual({ x: 10, y: 5, tcb: { bias: -0.25 } });
    const d = setPointTcb(c.doc, 1, { bias: null });
    expect(d.doc.points[1]).toEqual({ x: 10, y: 5 });
    expect('tcb' in d.doc.points[1]!).toBe(false);
    // Unchanged: the same document, so the store records no undo step.
    expect(setPointTcb(b.doc, 1, { tension: 0.5 }).doc).toBe(b.doc);
    expect(setPointTcb(doc3, 1, { tension: null }).doc).toBe(doc3);
  });

  it('the override travels with its point through move, insert and delete', () => {
    const set = setPointTcb(doc3, 1, { continuity: -1 }).doc;
    const moved = movePoint(set, 1, { x: 50, y: 60 }).doc;
    expect(moved.points[1]).toEqual({ x: 50, y: 60, tcb: { continuity: -1 } });
    const inserted = insertPoint(moved, 0, { x: -5, y: -5 }).doc;
    expect(inserted.points[2]).toEqual({ x: 50, y: 60, tcb: { continuity: -1 } });
    const deleted = deletePoint(inserted, 1).doc;
    expect(deleted.points.map((p) => p.tcb)).toEqual([undefined, { continuity: -1 }, undefined]);
  });

  it('each change is one undoable step', () => {
    const store = createStore(doc3);
    store.commit(setPointTcb(store.doc, 2, { tension: 0.3 }).doc);
    store.commit(setPointTcb(store.doc, 2, { bias: 0.6 }).doc);
    expect(store.doc.points[2]!.tcb).toEqual({ tension: 0.3, bias: 0.6 });
    store.undo();
    expect(store.doc.points[2]!.tcb).toEqual({ tension: 0.3 });
    store.undo();
    expect(store.doc.points[2]!.tcb).toBeUndefined();
    store.redo();
    expect(store.doc.points[2]!.tcb).toEqual({ tension: 0.3 });
  });

  it('the curve-wide settings are checked against their ranges, named as in the panel', () => {
    expect(() => setSettings(doc3, { alpha: 1.2 })).toThrow(/Alpha/);
    expect(() => setSettings(doc3, { kbTension: -2 })).toThrow(/TCB tension/);
    expect(() => setSettings(doc3, { kbContinuity: 2 })).toThrow(/Continuity/);
    expect(() => setSettings(doc3, { kbBias: 1.01 })).toThrow(/Bias/);
    expect(setSettings(doc3, { alpha: 1, kbBias: -1 }).doc.settings).toMatchObject({ alpha: 1, kbBias: -1 });
  });
});
