import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { clearPoints, setSettings } from '../../src/document/edits';
import { addPoint, deletePoint, insertPoint, movePoint } from '../../src/document/pointEdits';
import { EMPTY_DOCUMENT, LIMITS, type PathDocument } from '../../src/document/types';

const withPoints = (...xy: [number, number][]): PathDocument => ({
  ...EMPTY_DOCUMENT,
  points: xy.map(([x, y]) => ({ x, y })),
});

describe('document edits on degenerate documents', () => {
  it('adding to an empty path gives a one-point path', () => {
    const { doc, change } = addPoint(EMPTY_DOCUMENT, { x: 3, y: 4 });
    expect(doc.points).toEqual([{ x: 3, y: 4 }]);
    expect(change).toEqual({ kind: 'points' });
    expect(EMPTY_DOCUMENT.points).toEqual([]);
  });

  it('clearing an empty path returns the same document', () => {
    expect(clearPoints(EMPTY_DOCUMENT).doc).toBe(EMPTY_DOCUMENT);
  });

  it('moving, deleting a point that does not exist throws a RangeError', () => {
    expect(() => movePoint(EMPTY_DOCUMENT, 0, { x: 0, y: 0 })).toThrow(RangeError);
    expect(() => deletePoint(withPoints([1, 1]), 1)).toThrow(RangeError);
    expect(() => deletePoint(withPoints([1, 1]), -1)).toThrow(RangeError);
    expect(() => insertPoint(withPoints([1, 1]), 2, { x: 0, y: 0 })).toThrow(RangeError);
  });

  it('non-finite coordinates are refused with a RangeError', () => {
    expect(() => addPoint(EMPTY_DOCUMENT, { x: Number.NaN, y: 0 })).toThrow(/finite/);
    expect(() => movePoint(withPoints([0, 0]), 0, { x: 0, y: Infinity })).toThrow(RangeError);
  });
});

describe('document edits', () => {
  it('moving a point replaces only that point and hints its index', () => {
    const before = withPoints([0, 0], [10, 0], [20, 0]);
    const { doc, change } = movePoint(before, 1, { x: 10, y: 5 });
    expect(doc.points).toEqual([
      { x: 0, y: 0 },
      { x: 10, y: 5 },
      { x: 20, y: 0 },
    ]);
    expect(change).toEqual({ kind: 'point', index: 1 });
    expect(doc.points[0]).toBe(before.points[0]);
    expect(before.points[1]).toEqual({ x: 10, y: 0 });
  });

  it('moving a point onto itself returns the same document', () => {
    const before = withPoints([0, 0], [10, 0]);
    expect(movePoint(before, 1, { x: 10, y: 0 }).doc).toBe(before);
  });

  it('inserting puts the point at the index and shifts the rest', () => {
    const { doc } = insertPoint(withPoints([0, 0], [20, 0]), 1, { x: 10, y: 1 });
    expect(doc.points).toEqual([
      { x: 0, y: 0 },
      { x: 10, y: 1 },
      { x: 20, y: 0 },
    ]);
  });

  it('clearing removes the points and keeps the settings', () => {
    const before = { ...withPoints([0, 0], [1, 1]), settings: { ...EMPTY_DOCUMENT.settings, grain: 7 } };
    const { doc } = clearPoints(before);
    expect(doc.points).toEqual([]);
    expect(doc.settings.grain).toBe(7);
  });

  it('setting a value changes only that setting', () => {
    const { doc, change } = setSettings(EMPTY_DOCUMENT, { tension: 1.25 });
    expect(doc.settings).toEqual({ ...EMPTY_DOCUMENT.settings, tension: 1.25 });
    expect(change).toEqual({ kind: 'settings' });
  });

  it('setting values equal to the current ones returns the same document', () => {
    const s = EMPTY_DOCUMENT.settings;
    expect(setSettings(EMPTY_DOCUMENT, { grain: s.grain, profile: { kind: 'uniform' } }).doc).toBe(EMPTY_DOCUMENT);
  });

  it('a changed profile parameter counts as a change', () => {
    const a = setSettings(EMPTY_DOCUMENT, { profile: { kind: 'parabolic', t1: 0.2, t2: 0.8 } }).doc;
    const b = setSettings(a, { profile: { kind: 'parabolic', t1: 0.3, t2: 0.8 } }).doc;
    expect(b).not.toBe(a);
    expect(b.settings.profile).toEqual({ kind: 'parabolic', t1: 0.3, t2: 0.8 });
  });

  it('settings out of their limits are refused with a message naming the setting', () => {
    expect(() => setSettings(EMPTY_DOCUMENT, { tension: 2.5 })).toThrow(/Tension/);
    expect(() => setSettings(EMPTY_DOCUMENT, { grain: 0 })).toThrow(/Grain/);
    expect(() => setSettings(EMPTY_DOCUMENT, { grain: 2.5 })).toThrow(/whole number/);
    expect(() => setSettings(EMPTY_DOCUMENT, { density: LIMITS.density.max + 1 })).toThrow(/Density/);
    expect(() => setSettings(EMPTY_DOCUMENT, { speed: Number.NaN })).toThrow(/Speed/);
  });

  it('insert then delete at the same index restores the points, and never mutates the input (property)', () => {
    const point = fc.record({
      x: fc.double({ min: -1e4, max: 1e4, noNaN: true }),
      y: fc.double({ min: -1e4, max: 1e4, noNaN: true }),
    });
    fc.assert(
      fc.property(fc.array(point, { maxLength: 30 }), point, fc.nat(), (pts, p, k) => {
        const doc: PathDocument = { ...EMPTY_DOCUMENT, points: pts };
        const copy = JSON.stringify(doc);
        const index = k % (pts.length + 1);
        const inserted = insertPoint(doc, index, p).doc;
        expect(inserted.points.length).toBe(pts.length + 1);
        expect(inserted.points[index]).toEqual(p);
        expect(deletePoint(inserted, index).doc.points).toEqual(pts);
        expect(JSON.stringify(doc)).toBe(copy);
      }),
      { seed: 4242, numRuns: 200 },
    );
  });
});
