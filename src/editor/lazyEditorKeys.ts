// The editor's keyboard shortcuts (editorKeys.ts) are a chunk of their own, not part of the initial
// JavaScript. The chunk is imported at the first idle moment after the page has loaded, or earlier when
// the canvas gets the focus or a key is pressed; events that arrive before it is ready are kept, in order,
// and handed to it once it is, so no key press is lost.
import type { EditorContext } from './editorContext';
import type { EditorKeys } from './editorKeys';

export interface LazyEditorKeys extends EditorKeys {
  /** Starts importing the keys' chunk (once); resolves when they are ready, or false when it failed. */
  load(): Promise<boolean>;
}

type Call = (keys: EditorKeys) => void;

/** The arrow keys and Space: on the focused canvas they would scroll the page if nothing prevented it. */
function scrollsPage(e: KeyboardEvent): boolean {
  return e.key === ' ' || e.key.startsWith('Arrow');
}

/**
 * EditorKeys that import the real ones on first need (see the file's head). A failed import is reported
 * through `ctx.deps.onError` with what to do, the kept events are dropped, and the next event tries again.
 */
export function createLazyEditorKeys(ctx: EditorContext, signal: AbortSignal): LazyEditorKeys {
  let keys: EditorKeys | null = null;
  let pending: Promise<boolean> | null = null;
  let kept: Call[] = [];

  const load = (): Promise<boolean> => {
    pending ??= import('./editorKeys').then(
      (m) => {
        keys = m.createEditorKeys(ctx);
        const calls = kept;
        kept = [];
        // A destroyed editor's kept events are dropped with it.
        if (signal.aborted) return true;
        for (const call of calls) {
          // One failing event must not lose the ones after it (as with listeners, each runs on its own).
          try {
            call(keys);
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
            `Keyboard editing could not be loaded (${detail}). Pathlab fetches this part on first use: check ` +
              'the network connection, or reload the page, and try again.',
          ),
        );
        return false;
      },
    );
    return pending;
  };
  /** Runs `call` now when the keys are ready, else once they are. */
  const run = (call: Call): void => {
    if (keys) {
      call(keys);
      return;
    }
    kept.push(call);
    void load();
  };

  return {
    load,
    onKeyDown: (e) => {
      // The default action cannot wait for the import: keys that would scroll the page under the focused
      // canvas are held back now, as the editor holds them back.
      if (!keys && e.target === ctx.canvas && !e.ctrlKey && !e.metaKey && !e.altKey && scrollsPage(e)) {
        e.preventDefault();
      }
      run((k) => {
        k.onKeyDown(e);
      });
    },
    onKeyUp: (e) => {
      // Before the first key down there is nothing a key up could end.
      if (keys || kept.length > 0) {
        run((k) => {
          k.onKeyUp(e);
        });
      }
    },
    onBlur: () => {
      if (keys || kept.length > 0) {
        run((k) => {
          k.onBlur();
        });
      }
    },
    onCanvasFocus: () => {
      // Focus from a pointer shows no keyboard cursor: the keys load, with nothing to hand them.
      if (!keys && ctx.focusFromPointer) {
        void load();
        return;
      }
      run((k) => {
        k.onCanvasFocus();
      });
    },
    onCanvasBlur: () => {
      if (keys || kept.length > 0) {
        run((k) => {
          k.onCanvasBlur();
        });
      }
    },
  };
}
