import { describe, expect, it } from 'vitest';
import { createStore } from '../../src/document/store';
import { EMPTY_DOCUMENT, type PathDocument } from '../../src/document/types';

const withPoints = (doc: PathDocument, n: number): PathDocument => ({
  ...doc,
  points: Array.from({ length: n }, (_, i) => ({ x: i, y: 2 * i })),
});

describe('document store', () => {
  it('starts with nothing to undo or redo', () => {
    const store = createStore(EMPTY_DOCUMENT);
    expect(store.canUndo).toBe(false);
    expect(store.canRedo).toBe(false);
    expect(store.undo()).toBe(false);
    expect(store.redo()).toBe(false);
    expect(store.doc).toBe(EMPTY_DOCUMENT);
  });

  it('undo and redo restore the exact documents', () => {
    const store = createStore(EMPTY_DOCUMENT);
    const a = withPoints(EMPTY_DOCUMENT, 1);
    const b = withPoints(a, 2);
    store.commit(a);
    store.commit(b);
    expect(store.undo()).toBe(true);
    expect(store.doc).toBe(a);
    expect(store.undo()).toBe(true);
    expect(store.doc).toBe(EMPTY_DOCUMENT);
    expect(store.redo()).toBe(true);
    expect(store.redo()).toBe(true);
    expect(store.doc).toBe(b);
    expect(store.canRedo).toBe(false);
  });

  it('peek names the documents back and ahead; travel moves there with one notification', () => {
    const store = createStore(EMPTY_DOCUMENT);
    const a = withPoints(EMPTY_DOCUMENT, 1);
    const b = withPoints(a, 2);
    const c = withPoints(b, 3);
    for (const d of [a, b, c]) store.commit(d);
    expect([store.peek(0), store.peek(1), store.peek(3), store.peek(4), store.peek(-1)]).toEqual([
      c,
      b,
      EMPTY_DOCUMENT,
      null,
      null,
    ]);
    const heard: PathDocument[] = [];
    store.subscribe((d) => heard.push(d));
    expect(store.travel(2)).toBe(true);
    expect(store.doc).toBe(a);
    expect(heard).toEqual([a]);
    expect([store.peek(-1), store.peek(-2), store.peek(-3)]).toEqual([b, c, null]);
    // Beyond the history, or no move at all: nothing happens.
    expect(store.travel(2)).toBe(false);
    expect(store.travel(-3)).toBe(false);
    expect(store.travel(0)).toBe(false);
    expect(store.doc).toBe(a);
    expect(heard).toEqual([a]);
    expect(store.travel(-2)).toBe(true);
    expect(store.doc).toBe(c);
    expect(store.canRedo).toBe(false);
    // The history is the one undo and redo walk: three undos from c reach the start.
    expect(store.undo() && store.undo() && store.undo()).toBe(true);
    expect(store.doc).toBe(EMPTY_DOCUMENT);
  });

  it('a new edit after undo drops the redo branch', () => {
    const store = createStore(EMPTY_DOCUMENT);
    store.commit(withPoints(EMPTY_DOCUMENT, 1));
    store.undo();
    const c = withPoints(EMPTY_DOCUMENT, 3);
    store.commit(c);
    expect(store.canRedo).toBe(false);
    expect(store.doc).toBe(c);
  });

  it('commits with one merge key coalesce into a single undo step until endMerge', () => {
    const store = createStore(EMPTY_DOCUMENT);
    for (let n = 1; n <= 5; n++) store.commit(withPoints(EMPTY_DOCUMENT, n), { merge: 'drag' });
    store.endMerge();
    store.commit(withPoints(EMPTY_DOCUMENT, 9), { merge: 'drag' });
    store.undo();
    expect(store.doc.points).toHaveLength(5);
    store.undo();
    expect(store.doc).toBe(EMPTY_DOCUMENT);
  });

  it('merging is true from a merged commit until endMerge, an undo, a redo or an unmerged commit', () => {
    const store = createStore(EMPTY_DOCUMENT);
    const open = (): boolean => {
      store.commit(withPoints(store.doc, store.doc.points.length + 1), { merge: 'drag' });
      return store.merging;
    };
    expect(store.merging).toBe(false);
    expect(open()).toBe(true);
    store.endMerge();
    expect(store.merging).toBe(false);
    expect(open()).toBe(true);
    store.undo();
    expect(store.merging).toBe(false);
    open();
    store.undo();
    store.redo();
    expect(store.merging).toBe(false);
    open();
    store.commit(withPoints(store.doc, 1));
    expect(store.merging).toBe(false);
    open();
    store.commit(withPoints(store.doc, 2), { undoable: false });
    expect(store.merging).toBe(false);
  });

  it('mergeKey names the open run, and is undefined whenever merging is false', () => {
    const store = createStore(EMPTY_DOCUMENT);
    expect(store.mergeKey).toBeUndefined();
    store.commit(withPoints(store.doc, 1), { merge: 'drag' });
    expect(store.mergeKey).toBe('drag');
    store.commit(withPoints(store.doc, 2), { merge: 'slider' });
    expect(store.mergeKey).toBe('slider');
    store.commit(withPoints(store.doc, 3), { merge: 'slider', undoable: false });
    expect([store.mergeKey, store.merging]).toEqual([undefined, false]);
    store.commit(withPoints(store.doc, 4), { merge: 'drag' });
    store.endMerge();
    expect([store.mergeKey, store.merging]).toEqual([undefined, false]);
  });

  it('a non-undoable commit replaces the document without an undo step', () => {
    const store = createStore(EMPTY_DOCUMENT);
    const loaded = withPoints(EMPTY_DOCUMENT, 4);
    store.commit(loaded, { undoable: false });
    expect(store.doc).toBe(loaded);
    expect(store.canUndo).toBe(false);
  });

  it('notifies listeners with the change hint, and stops after unsubscribe', () => {
    const store = createStore(EMPTY_DOCUMENT);
    const seen: string[] = [];
    const off = store.subscribe((_doc, change) => seen.push(change.kind));
    store.commit(withPoints(EMPTY_DOCUMENT, 1), { change: { kind: 'point', index: 0 } });
    store.undo();
    off();
    store.redo();
    expect(seen).toEqual(['point', 'all']);
  });

  it('keeps at most the history limit of undo steps', () => {
    const store = createStore(EMPTY_DOCUMENT, 3);
    for (let n = 1; n <= 6; n++) store.commit(withPoints(EMPTY_DOCUMENT, n));
    let steps = 0;
    while (store.undo()) steps++;
    expect(steps).toBe(3);
    expect(store.doc.points).toHaveLength(3);
  });
});
