import type { Store } from '../document';
import type { EditorState } from './editorState';
import type { PathModel } from './pathModel';

/**
 * `window.__pathlab`: the hook the browser tests (tests/e2e) and `npm run bench:browser` use to read the
 * document, the geometry and the view, to load a document (store.commit), and to read the work per frame.
 * Not an API for users.
 */
export interface PathlabHook {
  readonly store: Store;
  readonly model: PathModel;
  readonly state: EditorState;
  /**
   * Work per frame, ms (rAF callback start to end of drawing), the most recent frames last: at least the
   * last 5,000 frames, at most 10,000 (trimmed by half at a time). Emptied by setting its length to 0.
   */
  readonly frameTimes: number[];
  /** flush: rasterise each frame before its time is taken (a 1-pixel read-back), for benchmarks. */
  readonly frameOptions: { flush: boolean };
  /** How many times the static layer was redrawn. */
  staticRebuilds(): number;
}

declare global {
  interface Window {
    __pathlab?: PathlabHook;
  }
}
