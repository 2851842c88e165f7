// The editor's keyboard shortcuts (editorKeys.ts) are a chunk of their own, not part of the initial
// JavaScript. The chunk is imported at the first idle moment after the page has loaded, or earlier when
// the canvas gets the focus or a key is pressed; events that arrive before it is ready are kept, in order,
// and handed to it once it is, so no key press is lost.
import { createDeferredPart } from './deferredPart';
import type { EditorContext } from './editorContext';
import type { EditorKeys } from './editorKeys';

export interface LazyEditorKeys extends EditorKeys {
  /** Starts importing the keys' chunk (once); resolves when they are ready, or false when it failed. */
  load(): Promise<boolean>;
}

/** The arrow keys and Space: on the focused canvas they would scroll the page if nothing prevented it. */
function scrollsPage(e: KeyboardEvent): boolean {
  return e.key === ' ' || e.key.startsWith('Arrow');
}

/**
 * EditorKeys that import the real ones on first need (see the file's head). A failed import is reported
 * through `ctx.deps.onError` with what to do, the kept events are dropped, and the next event tries again.
 */
export function createLazyEditorKeys(ctx: EditorContext, signal: AbortSignal): LazyEditorKeys {
  const part = createDeferredPart(
    ctx,
    signal,
    async () => (await import('./editorKeys')).createEditorKeys(ctx),
    'Keyboard editing',
  );
  /** Whether a key up or a blur has something to end: the keys are there, or a key down is kept for them. */
  const started = (): boolean => part.ready !== null || part.waiting > 0;

  return {
    load: part.load,
    onKeyDown: (e) => {
      // The default action cannot wait for the import: keys that would scroll the page under the focused
      // canvas are held back now, as the editor holds them back.
      if (part.ready === null && e.target === ctx.canvas && !e.ctrlKey && !e.metaKey && !e.altKey && scrollsPage(e)) {
        e.preventDefault();
      }
      part.run((k) => {
        k.onKeyDown(e);
      });
    },
    onKeyUp: (e) => {
      // Before the first key down there is nothing a key up could end.
      if (started()) {
        part.run((k) => {
          k.onKeyUp(e);
        });
      }
    },
    onBlur: () => {
      if (started()) {
        part.run((k) => {
          k.onBlur();
        });
      }
    },
    onCanvasFocus: () => {
      // Focus from a pointer shows no keyboard cursor: the keys load, with nothing to hand them.
      if (part.ready === null && ctx.focusFromPointer) {
        void part.load();
        return;
      }
      part.run((k) => {
        k.onCanvasFocus();
      });
    },
    onCanvasBlur: () => {
      if (started()) {
        part.run((k) => {
          k.onCanvasBlur();
        });
      }
    },
  };
}
