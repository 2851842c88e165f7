// The editor's pointer gestures (pointerGestures.ts, with the hit tests) are a chunk of their own, not part
// of the initial JavaScript. The chunk is imported at the first idle moment after the page has loaded, or
// earlier when a pointer comes over the canvas; events that arrive before it is ready are kept, in order, and
// handed to it once it is, so no press, drag or click is lost.
import { createDeferredPart } from './deferredPart';
import type { EditorContext } from './editorContext';
import type { PointerGestures } from './pointerGestures';

export interface LazyPointerGestures {
  readonly onPointerOver: (e: PointerEvent) => void;
  readonly onPointerDown: (e: PointerEvent) => void;
  readonly onPointerMove: (e: PointerEvent) => void;
  readonly onPointerUp: (e: PointerEvent) => void;
  readonly onPointerCancel: (e: PointerEvent) => void;
  /** Starts importing the gestures' chunk (once); resolves when they are ready, or false when it failed. */
  load(): Promise<boolean>;
}

type Call = (gestures: PointerGestures) => void;

/**
 * PointerGestures that import the real ones on first need (see the file's head). A failed import is
 * reported through `ctx.deps.onError` with what to do, the kept events are dropped, and the next press
 * tries again.
 */
export function createLazyPointerGestures(ctx: EditorContext, signal: AbortSignal): LazyPointerGestures {
  const part = createDeferredPart(
    ctx,
    signal,
    async () => (await import('./pointerGestures')).createPointerGestures(ctx),
    'Editing with the pointer',
  );
  /** Runs `call` now when the gestures are ready, else once they are (`start`: a press, which loads them). */
  const run = (call: Call, start: boolean): void => {
    // Moves and releases before any kept press have nothing to continue: only the hover cursor, which
    // the next move sets anyway.
    if (part.ready === null && !start && part.waiting === 0) {
      void part.load();
      return;
    }
    part.run(call);
  };

  return {
    load: part.load,
    onPointerOver: () => {
      if (part.ready === null) void part.load();
    },
    onPointerDown: (e) => {
      // The default action cannot wait for the import: a middle-button press would start the browser's
      // autoscroll, which the gestures prevent (a middle drag pans).
      if (part.ready === null && e.button === 1) e.preventDefault();
      run((g) => {
        g.onPointerDown(e);
      }, true);
    },
    onPointerMove: (e) => {
      run((g) => {
        g.onPointerMove(e);
      }, false);
    },
    onPointerUp: (e) => {
      run((g) => {
        g.onPointerUp(e);
      }, false);
    },
    onPointerCancel: (e) => {
      run((g) => {
        g.onPointerCancel(e);
      }, false);
    },
  };
}
