import { describe, expect, it } from 'vitest';
import {
  fileVersion,
  listVersions,
  versionText,
  VERSIONS_BUDGET_CHARS,
  VERSIONS_KEY,
  VERSIONS_LIMIT,
  type VersionStorage,
} from '../../src/document/versions';

/** An in-memory Storage with a quota in characters (keys and values), as browsers count it. */
class FakeStorage implements VersionStorage {
  data = new Map<string, string>();
  constructor(public quota = Infinity) {}
  used(): number {
    let n = 0;
    for (const [k, v] of this.data) n += k.length + v.length;
    return n;
  }
  getItem(key: string): string | null {
    return this.data.get(key) ?? null;
  }
  setItem(key: string, value: string): void {
    const before = this.data.get(key);
    const next = this.used() - (before === undefined ? 0 : key.length + before.length) + key.length + value.length;
    if (next > this.quota) throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
    this.data.set(key, value);
  }
  removeItem(key: string): void {
    this.data.delete(key);
  }
}

const blocked = (): never => {
  throw new DOMException('Access is denied for this document.', 'SecurityError');
};

const text = (i: number, pad = 0): string => `{"n":${i}${' '.repeat(pad)}}`;

describe('versions', () => {
  it('lists nothing on empty, blocked or damaged storage', () => {
    expect(listVersions(() => new FakeStorage())).toEqual([]);
    expect(listVersions(blocked)).toEqual([]);
    const s = new FakeStorage();
    s.data.set(VERSIONS_KEY, '{not json');
    expect(listVersions(() => s)).toEqual([]);
    s.data.set(VERSIONS_KEY, '[{"id":"../x","time":1,"points":1,"chars":1,"readable":true}, 7]');
    expect(listVersions(() => s)).toEqual([]);
    expect(versionText(blocked, 'abc')).toBeNull();
  });

  it('keeps a text with its time and point count, newest first', () => {
    const s = new FakeStorage();
    const a = fileVersion(() => s, text(1), { points: 3, time: 1000 });
    const b = fileVersion(() => s, text(2), { points: 0, time: 2000 });
    expect(a.ok && b.ok).toBe(true);
    const list = listVersions(() => s);
    expect(list.map((e) => [e.time, e.points, e.readable])).toEqual([
      [2000, 0, true],
      [1000, 3, true],
    ]);
    expect(versionText(() => s, list[1]!.id)).toBe(text(1));
  });

  it('keeps distinct documents: the same text again moves to the top with its new time', () => {
    const s = new FakeStorage();
    fileVersion(() => s, text(1), { points: 1, time: 1 });
    fileVersion(() => s, text(2), { points: 2, time: 2 });
    fileVersion(() => s, text(1), { points: 1, time: 3 });
    const list = listVersions(() => s);
    expect(list.map((e) => [e.time, versionText(() => s, e.id)])).toEqual([
      [3, text(1)],
      [2, text(2)],
    ]);
  });

  it(`keeps the last ${VERSIONS_LIMIT} and removes the texts of older ones`, () => {
    const s = new FakeStorage();
    for (let i = 0; i < VERSIONS_LIMIT + 5; i++) fileVersion(() => s, text(i), { points: i, time: i });
    const list = listVersions(() => s);
    expect(list).toHaveLength(VERSIONS_LIMIT);
    expect(list[0]!.points).toBe(VERSIONS_LIMIT + 4);
    expect(list.at(-1)!.points).toBe(5);
    // 20 texts and the index: nothing else left behind.
    expect(s.data.size).toBe(VERSIONS_LIMIT + 1);
  });

  it('stays within the character budget, oldest out first, and refuses a text over it', () => {
    const s = new FakeStorage();
    const big = Math.floor(VERSIONS_BUDGET_CHARS / 3);
    for (let i = 0; i < 4; i++) fileVersion(() => s, text(i, big), { points: i, time: i });
    const list = listVersions(() => s);
    expect(list.map((e) => e.points)).toEqual([3, 2]);
    expect(list.reduce((n, e) => n + e.chars, 0)).toBeLessThanOrEqual(VERSIONS_BUDGET_CHARS);
    const huge = fileVersion(() => s, text(9, VERSIONS_BUDGET_CHARS), { points: 9 });
    expect(huge).toEqual({
      ok: false,
      message: expect.stringMatching(/more than the 3,000,000 Recent keeps/) as unknown,
    });
    expect(listVersions(() => s).map((e) => e.points)).toEqual([3, 2]);
  });

  it('drops the oldest when the storage is full, and says so when even one does not fit', () => {
    const s = new FakeStorage();
    for (let i = 0; i < 3; i++) expect(fileVersion(() => s, text(i, 200), { points: i, time: i }).ok).toBe(true);
    s.quota = s.used() + 10; // full: a fourth fits only in place of the oldest
    expect(fileVersion(() => s, text(3, 200), { points: 3, time: 3 }).ok).toBe(true);
    expect(listVersions(() => s).map((e) => e.points)).toEqual([3, 2, 1]);
    const tooBig = fileVersion(() => s, text(4, s.quota), { points: 4, time: 4 });
    expect(tooBig).toEqual({ ok: false, message: expect.stringMatching(/storage for this site is full/) as unknown });
    // A text that could not fit even alone takes no other version with it.
    expect(listVersions(() => s).map((e) => e.points)).toEqual([3, 2, 1]);
    expect(s.used()).toBeLessThanOrEqual(s.quota);
  });

  it('keeps an unreadable text as not readable, and never throws on blocked storage', () => {
    const s = new FakeStorage();
    const r = fileVersion(() => s, 'undefined', { points: null, time: 5 });
    expect(r).toEqual({ ok: true, entry: expect.objectContaining({ readable: false, points: null }) as unknown });
    expect(listVersions(() => s)[0]!.readable).toBe(false);
    expect(fileVersion(blocked, text(1), { points: 1 })).toEqual({
      ok: false,
      message: expect.stringMatching(/SecurityError/) as unknown,
    });
  });
});
