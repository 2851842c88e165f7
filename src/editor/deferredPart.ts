// A part of the editor that is a chunk of its own (the keyboard shortcuts, the pointer gestures): imported on
// first need, with the calls made before it is ready kept, in order, and handed to it once it is, so that no
// key press or pointer event is lost.
import type { EditorContext } from './editorContext';

export interface DeferredPart<T> {
  /** The part once it is loaded; null before. */
  readonly ready: T | null;
  /** How many calls are kept for the part. */
  readonly waiting: number;
  /** Starts importing the part (once); resolves when it is ready, or false when the import failed. */
  readonly load: () => Promise<boolean>;
  /** Runs `call` now when the part is ready, else once it is (and starts the import). */
  readonly run: (call: (part: T) => void) => void;
}

/**
 * The part `importPart` makes, loaded on first need. A failed import is reported through `ctx.deps.onError`
 * as "`what` could not be loaded …" with what to do, the kept calls are dropped, and the next need tries
 * again; the kept calls of a destroyed editor (`signal` aborted) are dropped with it.
 */
export function createDeferredPart<T>(
  ctx: EditorContext,
  signal: AbortSignal,
  importPart: () => Promise<T>,
  what: string,
): DeferredPart<T> {
  let ready: T | null = null;
  let pending: Promise<boolean> | null = null;
  let kept: ((part: T) => void)[] = [];

  const load = (): Promise<boolean> => {
    pending ??= importPart().then(
      (part) => {
        ready = part;
        const calls = kept;
        kept = [];
        if (signal.aborted) return true;
        for (const call of calls) {
          // One failing call must not lose the ones after it (as with listeners, each runs on its own).
          try {
            call(part);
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
            `${what} could not be loaded (${detail}). Pathlab fetches this part on first use: check the network ` +
              'connection, or reload the page, and try again.',
          ),
        );
        return false;
      },
    );
    return pending;
  };

  return {
    get ready() {
      return ready;
    },
    get waiting() {
      return kept.length;
    },
    load,
    run: (call) => {
      if (ready !== null) {
        call(ready);
        return;
      }
      kept.push(call);
      void load();
    },
  };
}
