import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import {
  AUTOSAVE_DELAY_MS,
  AUTOSAVE_KEY,
  MERGED_REST_MS,
  SAVE_STEP_POINTS,
  startAutosave,
  storageWarning,
  type StorageLike,
} from '../../src/document/autosave';
import { restoreSaved } from '../../src/document/restoreSaved';
import { parseDocument, serialize } from '../../src/document/schema';
import { createStore } from '../../src/document/store';
import { DEFAULT_SETTINGS, EMPTY_DOCUMENT, type PathDocument } from '../../src/document/types';

/** An in-memory Storage that can be made full or blocked, and counts writes. */
class FakeStorage implements StorageLike {
  data = new Map<string, string>();
  writes = 0;
  full = false;
  getItem(key: string): string | null {
    return this.data.get(key) ?? null;
  }
  setItem(key: string, value: string): void {
    if (this.full) throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
    this.writes++;
    this.data.set(key, value);
  }
}

const blocked = (): never => {
  throw new DOMException('Access is denied for this document.', 'SecurityError');
};

const withPoints = (doc: PathDocument, n: number): PathDocument => ({
  ...doc,
  points: Array.from({ length: n }, (_, i) => ({ x: i * 10, y: i * 5 })),
});

beforeEach(() => {
  vi.useFakeTimers();
});
afterEach(() => {
  vi.useRealTimers();
});

describe('restoreSaved', () => {
  it('reports nothing saved on empty storage', () => {
    expect(restoreSaved(() => new FakeStorage())).toEqual({ kind: 'none' });
  });

  it('reports blocked storage without throwing', () => {
    const r = restoreSaved(blocked);
    expect(r.kind).toBe('unavailable');
    // What reading threw, worded for the user when the page shows it.
    expect(r.kind === 'unavailable' && 'error' in r && storageWarning(r.error)).toMatch(
      /Autosave is off.*SecurityError.*Export JSON/,
    );
    const throwingGet = restoreSaved(() => ({
      getItem: () => {
        throw new Error('broken');
      },
      setItem: () => undefined,
    }));
    expect(throwingGet.kind).toBe('unavailable');
  });

  it('ignores and reports a corrupt saved value, naming the problem', () => {
    for (const [text, why] of [
      ['{not json', /Not JSON/],
      ['{"format":"pathlab","version":9,"points":[]}', /Unsupported version 9/],
      ['{"format":"pathlab","version":1,"points":[[0,0],[1e999,1]]}', /points\[1\]\.x is not a finite number/],
      ['', /empty/],
    ] as const) {
      const s = new FakeStorage();
      s.data.set(AUTOSAVE_KEY, text);
      const r = restoreSaved(() => s);
      expect(r.kind).toBe('corrupt');
      expect(r.kind === 'corrupt' && r.message).toMatch(/could not be restored/);
      expect(r.kind === 'corrupt' && r.message).toMatch(why);
    }
  });

  it('restores a saved document exactly', () => {
    const doc: PathDocument = { points: [{ x: 0.1, y: 1 / 3 }], settings: { ...DEFAULT_SETTINGS, grain: 99 } };
    const s = new FakeStorage();
    s.data.set(AUTOSAVE_KEY, serialize(doc));
    expect(restoreSaved(() => s)).toEqual({ kind: 'restored', doc, text: serialize(doc) });
  });
});

describe('startAutosave', () => {
  it('saves nothing until something changes', () => {
    const s = new FakeStorage();
    startAutosave(createStore(EMPTY_DOCUMENT), { getStorage: () => s, onStatus: () => undefined });
    vi.advanceTimersByTime(10 * AUTOSAVE_DELAY_MS);
    expect(s.writes).toBe(0);
  });

  it('debounces: a burst of edits is one write, 200 ms after the last one', () => {
    const s = new FakeStorage();
    const store = createStore(EMPTY_DOCUMENT);
    const autosave = startAutosave(store, { getStorage: () => s, onStatus: () => undefined });
    for (let i = 1; i <= 10; i++) {
      store.commit(withPoints(store.doc, i));
      vi.advanceTimersByTime(AUTOSAVE_DELAY_MS - 1);
      expect(s.writes).toBe(0);
      expect(autosave.pending).toBe(true);
    }
    vi.advanceTimersByTime(1);
    expect(s.writes).toBe(1);
    expect(autosave.pending).toBe(false);
    expect(parseDocument(s.getItem(AUTOSAVE_KEY)!)).toEqual({ ok: true, doc: store.doc });
  });

  it('saves undo and redo too, and skips a write when the text did not change', () => {
    const s = new FakeStorage();
    const store = createStore(EMPTY_DOCUMENT);
    startAutosave(store, { getStorage: () => s, onStatus: () => undefined });
    store.commit(withPoints(store.doc, 3));
    vi.advanceTimersByTime(AUTOSAVE_DELAY_MS);
    store.undo();
    vi.advanceTimersByTime(AUTOSAVE_DELAY_MS);
    expect(parseDocument(s.getItem(AUTOSAVE_KEY)!)).toEqual({ ok: true, doc: EMPTY_DOCUMENT });
    store.redo();
    vi.advanceTimersByTime(AUTOSAVE_DELAY_MS);
    expect(s.writes).toBe(3);
    store.commit({ ...store.doc }); // a new object with the same content
    vi.advanceTimersByTime(AUTOSAVE_DELAY_MS);
    expect(s.writes).toBe(3);
  });

  it('a run of merged commits (a drag) is saved once, after it ends; leaving the page mid-run still saves it', () => {
    const s = new FakeStorage();
    const store = createStore(EMPTY_DOCUMENT);
    const autosave = startAutosave(store, { getStorage: () => s, onStatus: () => undefined });
    for (let i = 1; i <= 5; i++) {
      store.commit(withPoints(store.doc, i), { merge: 'drag' });
      vi.advanceTimersByTime(3 * AUTOSAVE_DELAY_MS); // a slow move: longer than the delay
    }
    expect(s.writes).toBe(0);
    expect(autosave.pending).toBe(true);
    store.endMerge();
    vi.advanceTimersByTime(AUTOSAVE_DELAY_MS);
    expect(s.writes).toBe(1);
    expect(autosave.pending).toBe(false);
    expect(parseDocument(s.getItem(AUTOSAVE_KEY)!)).toEqual({ ok: true, doc: store.doc });
    store.commit(withPoints(store.doc, 7), { merge: 'drag' });
    vi.advanceTimersByTime(3 * AUTOSAVE_DELAY_MS);
    expect(s.writes).toBe(1);
    autosave.flush(); // the page is hidden or left mid-drag
    expect(s.writes).toBe(2);
    expect(parseDocument(s.getItem(AUTOSAVE_KEY)!)).toEqual({ ok: true, doc: store.doc });
  });

  it('a run of merged commits that rests without ending (a slider left focused) is saved after its rest', () => {
    const s = new FakeStorage();
    const store = createStore(EMPTY_DOCUMENT);
    startAutosave(store, { getStorage: () => s, onStatus: () => undefined });
    store.commit(withPoints(store.doc, 3), { merge: 'slider:tension' });
    vi.advanceTimersByTime(MERGED_REST_MS - 1);
    expect(s.writes).toBe(0);
    vi.advanceTimersByTime(AUTOSAVE_DELAY_MS);
    expect(s.writes).toBe(1);
    expect(store.merging).toBe(true);
    expect(parseDocument(s.getItem(AUTOSAVE_KEY)!)).toEqual({ ok: true, doc: store.doc });
  });

  it('flush saves a pending change at once; dispose drops it', () => {
    const s = new FakeStorage();
    const store = createStore(EMPTY_DOCUMENT);
    const autosave = startAutosave(store, { getStorage: () => s, onStatus: () => undefined });
    autosave.flush();
    expect(s.writes).toBe(0);
    store.commit(withPoints(store.doc, 2));
    autosave.flush();
    expect(s.writes).toBe(1);
    store.commit(withPoints(store.doc, 4));
    autosave.dispose();
    vi.advanceTimersByTime(10 * AUTOSAVE_DELAY_MS);
    store.commit(withPoints(store.doc, 5));
    vi.advanceTimersByTime(10 * AUTOSAVE_DELAY_MS);
    expect(s.writes).toBe(1);
  });

  it('a large document is written out over several tasks, stored once whole; a change meanwhile is saved instead; leaving the page stores it at once', () => {
    const s = new FakeStorage();
    const store = createStore(EMPTY_DOCUMENT);
    const autosave = startAutosave(store, { getStorage: () => s, onStatus: () => undefined });
    const n = 3 * SAVE_STEP_POINTS + 5;
    store.commit(withPoints(store.doc, n));
    vi.advanceTimersByTime(AUTOSAVE_DELAY_MS);
    // Its first slice only: three more tasks, then the write.
    expect(s.writes).toBe(0);
    expect(autosave.pending).toBe(true);
    let tasks = 0;
    while (s.writes === 0 && tasks < 10) {
      vi.advanceTimersToNextTimer();
      tasks++;
    }
    expect(tasks).toBe(3);
    expect(s.writes).toBe(1);
    expect(autosave.pending).toBe(false);
    expect(s.getItem(AUTOSAVE_KEY)).toBe(serialize(store.doc));
    // A change while the text is being made: that save is dropped, the change's lands.
    store.commit(withPoints(store.doc, n + 1));
    vi.advanceTimersByTime(AUTOSAVE_DELAY_MS);
    store.commit(withPoints(store.doc, n + 2));
    vi.advanceTimersByTime(10 * AUTOSAVE_DELAY_MS);
    expect(s.writes).toBe(2);
    expect(s.getItem(AUTOSAVE_KEY)).toBe(serialize(store.doc));
    // Leaving the page mid-way: stored whole at once, and nothing after.
    store.commit(withPoints(store.doc, n + 3));
    vi.advanceTimersByTime(AUTOSAVE_DELAY_MS);
    expect(autosave.pending).toBe(true);
    autosave.flush();
    expect(s.writes).toBe(3);
    expect(s.getItem(AUTOSAVE_KEY)).toBe(serialize(store.doc));
    expect(autosave.pending).toBe(false);
    vi.advanceTimersByTime(10 * AUTOSAVE_DELAY_MS);
    expect(s.writes).toBe(3);
  });

  it('warns once when storage is full, keeps the document, and clears the warning when saving works again', () => {
    const s = new FakeStorage();
    const statuses: (string | null)[] = [];
    const store = createStore(EMPTY_DOCUMENT);
    startAutosave(store, { getStorage: () => s, onStatus: (w) => statuses.push(w) });
    s.full = true;
    for (let i = 1; i <= 3; i++) {
      store.commit(withPoints(store.doc, i));
      vi.advanceTimersByTime(AUTOSAVE_DELAY_MS);
    }
    expect(statuses).toHaveLength(1);
    expect(statuses[0]).toMatch(/storage for this site is full.*Export JSON/);
    expect(store.doc.points).toHaveLength(3);
    s.full = false;
    store.commit(withPoints(store.doc, 4));
    vi.advanceTimersByTime(AUTOSAVE_DELAY_MS);
    expect(statuses).toEqual([statuses[0], null]);
    expect(parseDocument(s.getItem(AUTOSAVE_KEY)!)).toEqual({ ok: true, doc: store.doc });
  });

  it('warns when storage is unavailable and never throws into the edit', () => {
    const statuses: (string | null)[] = [];
    const store = createStore(EMPTY_DOCUMENT);
    startAutosave(store, { getStorage: blocked, onStatus: (w) => statuses.push(w) });
    expect(() => {
      store.commit(withPoints(store.doc, 2));
      vi.advanceTimersByTime(AUTOSAVE_DELAY_MS);
    }).not.toThrow();
    expect(statuses).toEqual([expect.stringMatching(/Autosave is off.*SecurityError/)]);
    expect(store.doc.points).toHaveLength(2);
  });
});

describe('another writer', () => {
  it('keeps a text this tab did not write before overwriting it, and never passes its own', () => {
    const s = new FakeStorage();
    s.data.set(AUTOSAVE_KEY, serialize(withPoints(EMPTY_DOCUMENT, 1)));
    const kept: string[] = [];
    const store = createStore(EMPTY_DOCUMENT);
    startAutosave(store, {
      getStorage: () => s,
      onStatus: () => undefined,
      savedText: s.getItem(AUTOSAVE_KEY),
      keepForeign: (t) => (kept.push(t), null),
    });
    store.commit(withPoints(store.doc, 2));
    vi.advanceTimersByTime(AUTOSAVE_DELAY_MS);
    expect(kept).toEqual([]); // the restored text is this tab's own
    const theirs = serialize(withPoints(EMPTY_DOCUMENT, 7));
    s.data.set(AUTOSAVE_KEY, theirs); // another tab saves
    store.commit(withPoints(store.doc, 3));
    vi.advanceTimersByTime(AUTOSAVE_DELAY_MS);
    expect(kept).toEqual([theirs]);
    expect(parseDocument(s.getItem(AUTOSAVE_KEY)!)).toEqual({ ok: true, doc: store.doc });
  });

  it('writes nothing while the other text cannot be kept, and says why', () => {
    const s = new FakeStorage();
    const theirs = '{"format":"pathlab","version":2}';
    s.data.set(AUTOSAVE_KEY, theirs);
    const statuses: (string | null)[] = [];
    const store = createStore(EMPTY_DOCUMENT);
    startAutosave(store, {
      getStorage: () => s,
      onStatus: (w) => statuses.push(w),
      keepForeign: () => 'Autosave paused: no room.',
    });
    store.commit(withPoints(store.doc, 2));
    vi.advanceTimersByTime(AUTOSAVE_DELAY_MS);
    expect(s.getItem(AUTOSAVE_KEY)).toBe(theirs);
    expect(s.writes).toBe(0);
    expect(statuses).toEqual(['Autosave paused: no room.']);
  });

  it('saveSoon writes the unchanged document over another tab’s save', () => {
    const s = new FakeStorage();
    const store = createStore(withPoints(EMPTY_DOCUMENT, 2));
    const kept: string[] = [];
    const autosave = startAutosave(store, {
      getStorage: () => s,
      onStatus: () => undefined,
      keepForeign: (t) => (kept.push(t), null),
    });
    s.data.set(AUTOSAVE_KEY, 'theirs');
    autosave.saveSoon();
    vi.advanceTimersByTime(AUTOSAVE_DELAY_MS);
    expect(kept).toEqual(['theirs']);
    expect(parseDocument(s.getItem(AUTOSAVE_KEY)!)).toEqual({ ok: true, doc: store.doc });
  });

  it('changed saves a change made before autosave started over the restored text, as its own', () => {
    const s = new FakeStorage();
    const restored = serialize(withPoints(EMPTY_DOCUMENT, 2));
    s.data.set(AUTOSAVE_KEY, restored);
    const store = createStore(withPoints(EMPTY_DOCUMENT, 2));
    store.commit(withPoints(EMPTY_DOCUMENT, 3));
    const kept: string[] = [];
    const autosave = startAutosave(store, {
      getStorage: () => s,
      onStatus: () => undefined,
      savedText: restored,
      keepForeign: (t) => (kept.push(t), null),
    });
    autosave.changed();
    vi.advanceTimersByTime(AUTOSAVE_DELAY_MS);
    expect(kept).toEqual([]);
    expect(parseDocument(s.getItem(AUTOSAVE_KEY)!)).toEqual({ ok: true, doc: store.doc });
  });

  it('a save whose storage cannot be read writes nothing', () => {
    const s = new FakeStorage();
    s.data.set(AUTOSAVE_KEY, 'earlier work');
    const statuses: (string | null)[] = [];
    const store = createStore(EMPTY_DOCUMENT);
    startAutosave(store, {
      getStorage: () => ({
        getItem: () => {
          throw new DOMException('denied', 'SecurityError');
        },
        setItem: (k, v) => {
          s.setItem(k, v);
        },
      }),
      onStatus: (w) => statuses.push(w),
    });
    store.commit(withPoints(store.doc, 2));
    vi.advanceTimersByTime(AUTOSAVE_DELAY_MS);
    expect(s.getItem(AUTOSAVE_KEY)).toBe('earlier work');
    expect(statuses).toEqual([expect.stringMatching(/Autosave is off.*SecurityError/)]);
  });
});

describe('storageWarning', () => {
  it('recognises quota errors by name and legacy code', () => {
    expect(storageWarning({ name: 'NS_ERROR_DOM_QUOTA_REACHED' })).toMatch(/full/);
    expect(storageWarning({ name: 'Error', code: 22 })).toMatch(/full/);
    expect(storageWarning(new TypeError('x'))).toMatch(/Autosave is off.*TypeError/);
    expect(storageWarning('weird')).toMatch(/Autosave is off/);
  });
});
