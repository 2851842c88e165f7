import type { Store } from './document';
import type { EditorState } from './editor';
import type { AnimationState } from './motion';
import type { PathModel } from './path';

/**
 * `window.__pathlab`: what the browser tests (tests/e2e) and `npm run bench:browser` read and drive — the
 * document, the geometry, the view, the animation state and the work per frame. It exists only in the test
 * build (`vite build --mode test`); the product bundle has none of it. Not an API for users.
 */
export interface PathlabHook {
  readonly store: Store;
  readonly model: PathModel;
  readonly state: EditorState;
  /** The car's animation state as last stepped. */
  readonly animation: Readonly<AnimationState>;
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

/** Whether this is the test build: a constant, so the product build drops every use of the hook. */
export const TEST_BUILD = import.meta.env.MODE === 'test';

/** Publishes the hook on `window`. */
export function installTestHook(hook: PathlabHook): void {
  window.__pathlab = hook;
}
