// The editor's pointer gestures (pointerGestures.ts, with the hit tests) are a chunk of their own, not part
// of the initial JavaScript. The chunk is imported at the first idle moment after the page has loaded, or
// earlier when a pointer comes over the canvas; events that arrive before it is ready are kept, in order, and
// handed to it once it is, so no press, drag or click is lost.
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
  let gestures: PointerGestures | null = null;
  let pending: Promise<boolean> | null = null;
  let kept: Call[] = [];

  const load = (): Promise<boolean> => {
    pending ??= import('./pointerGestures').then(
      (m) => {
        gestures = m.createPointerGestures(ctx);
        const calls = kept;
        kept = [];
        // A destroyed editor's kept events are dropped with it.
        if (signal.aborted) return true;
        for (const call of calls) {
          // One failing event must not lose the ones after it (as with listeners, each runs on its own).
          try {
            call(gestures);
          } catch (error) {
            ctx.deps.onError(error);
          }
        }
        return true;
      },
      (error: unknown) => {
        pending = null;
        kept = [];
        const detail = error instanceof Error ? error.message : String(error);
        ctx.deps.onError(
          new Error(
            `Editing with the pointer could not be loaded (${detail}). Pathlab fetches this part on first use: ` +
              'check the network connection, or reload the page, and try again.',
          ),
        );
        return false;
      },
    );
    return pending;
  };
  /** Runs `call` now when the gestures are ready, else once they are (`start`: a press, which loads them). */
  const run = (call: Call, start: boolean): void => {
    if (gestures) {
      call(gestures);
      return;
    }
    // Moves and releases before any kept press have nothing to continue: only the hover cursor, which
    // the next move sets anyway.
    if (!start && kept.length === 0) {
      void load();
      return;
    }
    kept.push(call);
    void load();
  };

  return {
    load,
    onPointerOver: () => {
      if (!gestures) void load();
    },
    onPointerDown: (e) => {
      // The default action cannot wait for the import: a middle-button press would start the browser's
      // autoscroll, which the gestures prevent (a middle drag pans).
      if (!gestures && e.button === 1) e.preventDefault();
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
