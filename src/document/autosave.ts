/**
 * @file Autosave: the document goes to localStorage (schema JSON, compact) shortly after every change,
 * and comes back on load. Storage is injected (a getter, because merely reading `window.localStorage`
 * throws a SecurityError where storage is blocked), so all of this runs in unit tests with a fake.
 * Failures never throw into the app: they become one warning text for the UI, and the app keeps working.
 */
import { AUTOSAVE_KEY, type StorageLike } from './savedText';
import { serialize, serializeSteps } from './serialize';
import type { Store } from './store';

/** Quiet time after the last change before saving, ms. */
export const AUTOSAVE_DELAY_MS = 200;
/** How long a run of merged commits that has not ended must rest before it is saved anyway, ms. */
export const MERGED_REST_MS = 2000;
/**
 * A document of more points than this is written out this many points per task (serializeSteps), the text
 * stored once it is whole: the heaviest document's text took 111–114 ms in one task (a trace of
 * `npm run bench:heaviest`'s drag), a slice of this many points a few.
 */
export const SAVE_STEP_POINTS = 20_000;

export { AUTOSAVE_KEY, readSaved, type Saved, type StorageLike } from './savedText';

const KEEP_WORK = 'Your work stays in this tab only: use Export JSON to keep it.';

function errorName(e: unknown): string {
  return typeof e === 'object' && e !== null && 'name' in e ? String(e.name) : 'Error';
}

function isQuotaError(e: unknown): boolean {
  if (typeof e !== 'object' || e === null) return false;
  const { name, code } = e as { name?: unknown; code?: unknown };
  // 22: Chromium/WebKit legacy code; 1014 and NS_ERROR_DOM_QUOTA_REACHED: Firefox.
  return name === 'QuotaExceededError' || name === 'NS_ERROR_DOM_QUOTA_REACHED' || code === 22 || code === 1014;
}

/** The user-facing text for a storage failure. */
export function storageWarning(e: unknown): string {
  if (isQuotaError(e)) {
    return (
      'Autosave failed: the browser’s storage for this site is full, so your latest changes are not saved. ' + KEEP_WORK
    );
  }
  return `Autosave is off: this browser does not let Pathlab use storage here (${errorName(e)}). ${KEEP_WORK}`;
}

export interface AutosaveOptions {
  /** Returns the storage; may throw (SecurityError) where storage is blocked. Called on every save. */
  getStorage: () => StorageLike;
  key?: string;
  /** Debounce delay, ms; default AUTOSAVE_DELAY_MS. */
  delayMs?: number;
  /**
   * Called with a warning text when a save fails, and with null when a save succeeds after a failure.
   * Called only when the state changes, so a full disk does not repeat the same warning on every edit.
   */
  onStatus: (warning: string | null) => void;
  /** The text now in storage that this tab restored (or has kept elsewhere): overwriting it loses nothing. */
  savedText?: string | null;
  /**
   * Called before a save would overwrite a text this tab did not write (another tab's save): it must keep
   * that text elsewhere (Recent) and return null, or return a warning, and then nothing is written.
   */
  keepForeign?: (text: string) => string | null;
}

export interface Autosave {
  /** Saves now if a save is pending (e.g. on `pagehide`). */
  flush(): void;
  /** Schedules a save of the current document even though it did not change (e.g. to reclaim the storage). */
  saveSoon(): void;
  /**
   * Schedules a save as a change of the document does: for a change made before autosave started. Unlike
   * saveSoon, the text this tab restored (`savedText`) is still overwritten as its own, not kept as a foreign one.
   */
  changed(): void;
  /** True while a change waits for its save. */
  readonly pending: boolean;
  /** Stops listening and drops a pending save. */
  dispose(): void;
}

/** The autosave of a tab that must not write (storage unreadable, or an unreadable save not yet kept elsewhere). */
export const NO_AUTOSAVE: Autosave = {
  flush: () => undefined,
  saveSoon: () => undefined,
  changed: () => undefined,
  pending: false,
  dispose: () => undefined,
};

/**
 * Saves `store`'s document `delayMs` after the last change (a trailing debounce); a run of merged commits
 * once it has ended or rested (see `save` below). Each save first reads
 * what is stored: a text this tab did not write goes to `keepForeign` before it is overwritten.
 */
export function startAutosave(store: Store, options: AutosaveOptions): Autosave {
  const key = options.key ?? AUTOSAVE_KEY;
  const delay = options.delayMs ?? AUTOSAVE_DELAY_MS;
  let timer: ReturnType<typeof setTimeout> | undefined;
  let lastSaved: string | null | undefined = options.savedText;
  let warning: string | null = null;

  const report = (next: string | null): void => {
    if (next === warning) return;
    warning = next;
    options.onStatus(next);
  };

  /** A large document's text being made in steps (SAVE_STEP_POINTS); a change drops it (schedule). */
  let job: { readonly steps: Generator<void, string, void> } | null = null;

  const write = (): void => {
    timer = undefined;
    const doc = store.doc;
    if (doc.points.length > SAVE_STEP_POINTS) {
      job = { steps: serializeSteps(doc, SAVE_STEP_POINTS) };
      step(job);
    } else put(serialize(doc));
  };
  const step = (current: NonNullable<typeof job>): void => {
    // A change meanwhile drops the job (schedule) and is saved in its turn.
    if (job !== current) return;
    const r = current.steps.next();
    if (!r.done) {
      setTimeout(step, 0, current);
      return;
    }
    job = null;
    put(r.value);
  };
  /** Stores `text` unless it is what this tab stored last. */
  const put = (text: string): void => {
    if (text === lastSaved) return;
    try {
      const storage = options.getStorage();
      // Never overwrite what another tab saved without keeping it first.
      const current = storage.getItem(key);
      if (current === text) {
        lastSaved = text;
        report(null);
        return;
      }
      if (current !== null && current !== lastSaved && options.keepForeign) {
        const refused = options.keepForeign(current);
        if (refused !== null) {
          report(refused);
          return;
        }
      }
      storage.setItem(key, text);
      lastSaved = text;
      report(null);
    } catch (e) {
      report(storageWarning(e));
    }
  };

  // A run of merged commits (a drag, a slider held) is saved once it ends, or once it has rested for
  // MERGED_REST_MS, not between its moves: serialising a large document takes a while, and a drag of one
  // whose moves come slower than the delay would pay it on every move. Leaving the page still writes it
  // (flush).
  let changedAt = 0;
  const save = (): void => {
    if (store.merging && Date.now() - changedAt < MERGED_REST_MS) timer = setTimeout(save, delay);
    else write();
  };
  const schedule = (): void => {
    job = null;
    changedAt = Date.now();
    if (timer !== undefined) clearTimeout(timer);
    timer = setTimeout(save, delay);
  };
  const unsubscribe = store.subscribe(schedule);

  return {
    flush() {
      if (timer === undefined && job === null) return;
      clearTimeout(timer);
      timer = undefined;
      job = null;
      // Leaving the page: the whole text now.
      put(serialize(store.doc));
    },
    saveSoon() {
      lastSaved = undefined;
      schedule();
    },
    changed: schedule,
    get pending() {
      return timer !== undefined || job !== null;
    },
    dispose() {
      if (timer !== undefined) clearTimeout(timer);
      timer = undefined;
      job = null;
      unsubscribe();
    },
  };
}
