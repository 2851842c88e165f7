import type { Change, CommitOptions, PathDocument, Store } from '../document';

/**
 * A Store that checks every document before it becomes current: `prepare(next, change)` (the recompute
 * pipeline) runs first, and when it throws, `onError` gets the error and the document stays as it was —
 * no commit, no undo step. Everything else forwards to `store`. The panel and the editor commit through it.
 */
export function guardStore(
  store: Store,
  prepare: (next: PathDocument, change: Change) => void,
  onError: (error: unknown) => void,
): Store {
  return {
    get doc() {
      return store.doc;
    },
    get canUndo() {
      return store.canUndo;
    },
    get canRedo() {
      return store.canRedo;
    },
    commit(next: PathDocument, options: CommitOptions = {}) {
      if (next === store.doc) return;
      try {
        prepare(next, options.change ?? { kind: 'all' });
      } catch (error) {
        onError(error);
        return;
      }
      store.commit(next, options);
    },
    endMerge: () => {
      store.endMerge();
    },
    undo: () => store.undo(),
    redo: () => store.redo(),
    subscribe: (listener) => store.subscribe(listener),
  };
}
