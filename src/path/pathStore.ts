import type { CommitOptions, PathDocument, Store } from '../document';
import type { PathModel } from './pathModel';

/**
 * The document store the app edits through, and the one place the derived path is recomputed. A commit
 * first brings `model` up to date with the new document; when the math refuses it (a RangeError, say),
 * `onError` gets the error and the document stays as it was — no commit, no undo step. Undo and redo
 * restore documents that were committed before, and the model follows them as the base store notifies
 * (this store subscribes first, so every other listener sees the model already current). Everything else
 * forwards to `store`.
 */
export function createPathStore(store: Store, model: PathModel, onError: (error: unknown) => void): Store {
  store.subscribe((doc, change) => {
    if (model.doc === doc) return;
    try {
      model.update(doc, change);
    } catch (error) {
      onError(error);
    }
  });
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
        model.update(next, options.change ?? { kind: 'all' });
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
