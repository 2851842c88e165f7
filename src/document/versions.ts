/**
 * @file Recent versions: the last {@link VERSIONS_LIMIT} distinct documents the user had, kept in
 * localStorage beside the autosave, each with its time and point count, so that nothing the app replaces
 * (by an import, a share link, an example, another tab's save, a restore) is lost when the tab closes.
 *
 * Layout: one small index under {@link VERSIONS_KEY} (a JSON array, newest first) and each version's
 * text under `pathlab.version.<id>`, written in one task (text first, then the index that names it);
 * an index entry whose text is missing is left out of the list. The texts share the origin's
 * localStorage quota (about 5 M characters in Chromium, Firefox and Safari) with the autosave, so they are
 * kept within {@link VERSIONS_BUDGET_CHARS}: the oldest go first when a new one would not fit.
 *
 * A text the app cannot read (an unreadable autosave) is kept the same way, marked `readable: false`,
 * so that the user can download it. Storage is injected, as in autosave.ts; nothing here throws.
 */
import type { StorageLike } from './autosave';

/** The storage calls versions need: Web Storage's getItem, setItem and removeItem. */
export interface VersionStorage extends StorageLike {
  removeItem(key: string): void;
}

/** The localStorage key of the index of recent versions. */
export const VERSIONS_KEY = 'pathlab.versions';

/** The prefix of each version's text key. */
export const VERSION_TEXT_PREFIX = 'pathlab.version.';

/** Most versions kept. */
export const VERSIONS_LIMIT = 20;

/**
 * Most characters of version text kept, together: with a 10 MB autosave limit per document it leaves
 * room in a ~5 M-character quota for the current document of ordinary size.
 */
export const VERSIONS_BUDGET_CHARS = 3_000_000;

/** One kept version, as the Recent list shows it. */
export interface VersionEntry {
  readonly id: string;
  /** When it was filed, ms since the epoch. */
  readonly time: number;
  /** Its control points; null for an unreadable text. */
  readonly points: number | null;
  /** Its length, characters. */
  readonly chars: number;
  /** false: a text Pathlab could not read (kept to download, not to restore). */
  readonly readable: boolean;
}

export type FileResult =
  | { ok: true; entry: VersionEntry }
  /** Not kept; `message` says why, for the user. */
  | { ok: false; message: string };

const textKey = (id: string): string => VERSION_TEXT_PREFIX + id;

function isEntry(v: unknown): v is VersionEntry {
  if (typeof v !== 'object' || v === null) return false;
  const e = v as Record<string, unknown>;
  return (
    typeof e.id === 'string' &&
    /^[a-z0-9]{1,24}$/.test(e.id) &&
    typeof e.time === 'number' &&
    Number.isFinite(e.time) &&
    (e.points === null || (typeof e.points === 'number' && Number.isInteger(e.points) && e.points >= 0)) &&
    typeof e.chars === 'number' &&
    Number.isInteger(e.chars) &&
    e.chars >= 0 &&
    typeof e.readable === 'boolean'
  );
}

/** The index as stored; [] when there is none or it is damaged (a damaged index is rebuilt on the next filing). */
function readIndex(storage: VersionStorage): VersionEntry[] {
  const text = storage.getItem(VERSIONS_KEY);
  if (text === null) return [];
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch {
    return [];
  }
  return Array.isArray(value) ? value.filter(isEntry) : [];
}

/** The kept versions, newest first; [] when storage cannot be read. */
export function listVersions(getStorage: () => VersionStorage): VersionEntry[] {
  try {
    const storage = getStorage();
    return readIndex(storage).filter((e) => storage.getItem(textKey(e.id)) !== null);
  } catch {
    return [];
  }
}

/** The text of version `id`, or null when it is gone or storage cannot be read. */
export function versionText(getStorage: () => VersionStorage, id: string): string | null {
  try {
    return getStorage().getItem(textKey(id));
  } catch {
    return null;
  }
}

function errorName(e: unknown): string {
  return typeof e === 'object' && e !== null && 'name' in e ? String(e.name) : 'Error';
}

export interface FileOptions {
  /** Control points of the document, or null for a text Pathlab cannot read. */
  points: number | null;
  /** Filing time, ms since the epoch; default Date.now(). */
  time?: number;
}

/**
 * Keeps `text` as the newest version. A text already kept moves to the top with the new time (the list
 * holds distinct documents). Older versions are dropped past {@link VERSIONS_LIMIT} or the budget, and
 * when the storage is full and dropping them makes room. Never throws.
 */
export function fileVersion(getStorage: () => VersionStorage, text: string, options: FileOptions): FileResult {
  if (text.length > VERSIONS_BUDGET_CHARS) {
    return {
      ok: false,
      message: `it is ${text.length.toLocaleString('en-US')} characters, more than the ${VERSIONS_BUDGET_CHARS.toLocaleString('en-US')} Recent keeps`,
    };
  }
  let storage: VersionStorage;
  let index: VersionEntry[];
  try {
    storage = getStorage();
    index = readIndex(storage);
  } catch (e) {
    return { ok: false, message: `this browser does not let Pathlab use storage here (${errorName(e)})` };
  }
  const time = options.time ?? Date.now();
  const same = index.find((e) => e.chars === text.length && storage.getItem(textKey(e.id)) === text);
  const id = same?.id ?? `${time.toString(36)}${Math.floor(Math.random() * 36 ** 4).toString(36)}`;
  const entry: VersionEntry = {
    id,
    time,
    points: options.points,
    chars: text.length,
    readable: options.points !== null,
  };
  const kept = [entry, ...index.filter((e) => e.id !== id)];

  const drop = (e: VersionEntry): void => {
    try {
      storage.removeItem(textKey(e.id));
    } catch {
      // Storage refused the removal: the text stays, unnamed, and the list no longer shows it.
    }
  };
  // Within the count and the budget, oldest out first.
  let chars = kept.reduce((sum, e) => sum + e.chars, 0);
  while (kept.length > VERSIONS_LIMIT || (chars > VERSIONS_BUDGET_CHARS && kept.length > 1)) {
    const old = kept.pop()!;
    chars -= old.chars;
    drop(old);
  }
  // Write the text, then the index; on a full storage, drop the oldest and try again.
  for (;;) {
    try {
      if (!same) storage.setItem(textKey(id), text);
      storage.setItem(VERSIONS_KEY, JSON.stringify(kept));
      return { ok: true, entry };
    } catch (e) {
      // Older versions go only when removing them all would make room: a text that cannot fit anyway
      // must not take the others with it.
      const older = kept.slice(1).reduce((sum, k) => sum + k.chars, 0);
      if (kept.length <= 1 || older < (same ? 0 : text.length)) {
        if (!same) drop(entry);
        return { ok: false, message: `the browser’s storage for this site is full (${errorName(e)})` };
      }
      drop(kept.pop()!);
    }
  }
}
