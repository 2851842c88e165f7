import type { PathDocument } from './types';

/**
 * What an edit changed, so that listeners can recompute only what they must.
 * `point`: exactly one point moved (index); `points`: the point list changed otherwise;
 * `settings`: only settings changed; `all`: anything (undo, redo, load).
 */
export type Change = { kind: 'point'; index: number } | { kind: 'points' } | { kind: 'settings' } | { kind: 'all' };

export interface CommitOptions {
  /** What the edit changed; default `{ kind: 'all' }`. */
  change?: Change;
  /**
   * Consecutive commits with the same merge key coalesce into one undo step (a drag, a slider being
   * dragged) until `endMerge()` is called or a commit with another key arrives.
   */
  merge?: string;
  /** false: replace the document without an undo step (e.g. restoring autosave on load). Default true. */
  undoable?: boolean;
}

export type Listener = (doc: PathDocument, change: Change) => void;

export interface Store {
  /** The current document. */
  readonly doc: PathDocument;
  /**
   * A committed document that is not current yet because its derived geometry is still being computed
   * (a large path, src/path's store); null or absent when there is none.
   */
  readonly pending?: PathDocument | null;
  readonly canUndo: boolean;
  readonly canRedo: boolean;
  /**
   * True while a run of merged commits is open (a drag, a slider held): the next commit with the same key
   * joins the last undo step. `endMerge()`, an undo, a redo or another commit closes it.
   */
  readonly merging: boolean;
  /** The merge key of that open run (the key a commit joins it with); undefined when none is open. */
  readonly mergeKey: string | undefined;
  /** Makes `next` the current document and notifies listeners. A commit of the same object is a no-op. */
  commit(next: PathDocument, options?: CommitOptions): void;
  /** Ends the current merge run, so the next commit starts a new undo step. */
  endMerge(): void;
  /** Steps back one edit; false when there is nothing to undo. */
  undo(): boolean;
  /** Steps forward one edit; false when there is nothing to redo. */
  redo(): boolean;
  /**
   * The document `steps` undo steps back (negative: redo steps ahead; 0: the current one), or null when the
   * history does not reach that far.
   */
  peek(steps: number): PathDocument | null;
  /**
   * Moves `steps` undo steps back (negative: redo steps ahead) at once, notifying the listeners once, of the
   * document it lands on; false, and nothing moves, when the history does not reach that far.
   */
  travel(steps: number): boolean;
  /** Calls `listener` after every change; returns the unsubscribe function. */
  subscribe(listener: Listener): () => void;
}

/** Undo depth: older steps are dropped. */
export const HISTORY_LIMIT = 500;

/** Creates the document store: the one place the document changes, with linear undo/redo. */
export function createStore(initial: PathDocument, limit = HISTORY_LIMIT): Store {
  let doc = initial;
  const past: PathDocument[] = [];
  let future: PathDocument[] = [];
  let mergeKey: string | undefined;
  const listeners = new Set<Listener>();

  const notify = (change: Change): void => {
    for (const l of listeners) l(doc, change);
  };

  function travel(steps: number): boolean {
    if (steps === 0 || !Number.isInteger(steps)) return false;
    if (steps > 0 ? steps > past.length : -steps > future.length) return false;
    for (let k = 0; k < Math.abs(steps); k++) {
      if (steps > 0) {
        future.push(doc);
        doc = past.pop()!;
      } else {
        past.push(doc);
        doc = future.pop()!;
      }
    }
    mergeKey = undefined;
    notify({ kind: 'all' });
    return true;
  }

  return {
    get doc() {
      return doc;
    },
    get canUndo() {
      return past.length > 0;
    },
    get canRedo() {
      return future.length > 0;
    },
    get merging() {
      return mergeKey !== undefined;
    },
    get mergeKey() {
      return mergeKey;
    },
    commit(next, options = {}) {
      if (next === doc) return;
      const undoable = options.undoable ?? true;
      if (undoable) {
        const coalesce = options.merge !== undefined && options.merge === mergeKey && past.length > 0;
        if (!coalesce) {
          past.push(doc);
          if (past.length > limit) past.shift();
        }
        future = [];
        mergeKey = options.merge;
      } else {
        mergeKey = undefined;
      }
      doc = next;
      notify(options.change ?? { kind: 'all' });
    },
    endMerge() {
      mergeKey = undefined;
    },
    undo() {
      return travel(1);
    },
    redo() {
      return travel(-1);
    },
    travel,
    peek(steps) {
      if (steps === 0) return doc;
      if (steps > 0) return past[past.length - steps] ?? null;
      return future[future.length + steps] ?? null;
    },
    subscribe(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
  };
}
