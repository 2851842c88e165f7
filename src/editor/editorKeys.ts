import { deletePoint, movePoint } from '../document';
import { world } from '../view';
import type { EditorContext } from './editorContext';
import { isTypingTarget } from './isTypingTarget';

export interface EditorKeys {
  readonly onKeyDown: (e: KeyboardEvent) => void;
  readonly onKeyUp: (e: KeyboardEvent) => void;
  /** The window lost focus: a run of nudges ends without a keyup. */
  readonly onBlur: () => void;
}

/**
 * The editor's keyboard shortcuts: Delete/Backspace deletes the selected point; Escape clears the
 * selection; Ctrl/Cmd+Z undoes, Ctrl/Cmd+Shift+Z and Ctrl+Y redo; arrow keys nudge the selected point by
 * 1 world px (Shift: 10), one undo step per run of presses; Space plays and pauses while the canvas has
 * the focus (panning is a drag on empty canvas or with the middle button); `?` opens the help. An open
 * modal dialog owns the keys.
 */
export function createEditorKeys(ctx: EditorContext): EditorKeys {
  const { store, state } = ctx.deps;
  let nudgeCount = 0;
  let nudging: string | null = null;

  const nudge = (dx: number, dy: number): void => {
    const index = state.selected;
    const doc = store.doc;
    if (index === null || index >= doc.points.length) return;
    const p = doc.points[index]!;
    if (nudging === null) nudging = `nudge-${++nudgeCount}`;
    ctx.apply(() => movePoint(doc, index, world(p.x + dx, p.y + dy)), { merge: nudging });
  };

  const onKeyDown = (e: KeyboardEvent): void => {
    if (e.target instanceof Element && e.target.closest('dialog[open]')) return;
    const mod = e.ctrlKey || e.metaKey;
    if (mod && !e.altKey) {
      const key = e.key.toLowerCase();
      if (key === 'z' || key === 'y') {
        // Text fields keep their own undo.
        if (isTypingTarget(e.target, true)) return;
        e.preventDefault();
        if (key === 'y' || e.shiftKey) store.redo();
        else store.undo();
      }
      return;
    }
    if (e.key === '?' && !e.altKey && !isTypingTarget(e.target, true)) {
      e.preventDefault();
      ctx.deps.showHelp?.();
      return;
    }
    if (isTypingTarget(e.target)) return;
    switch (e.key) {
      case ' ':
        if (e.target !== ctx.canvas) return;
        e.preventDefault();
        if (!e.repeat) ctx.deps.togglePlay?.();
        return;
      case 'Delete':
      case 'Backspace': {
        const index = state.selected;
        if (index === null || index >= store.doc.points.length) return;
        e.preventDefault();
        const doc = store.doc;
        if (ctx.apply(() => deletePoint(doc, index))) ctx.select(null);
        return;
      }
      case 'Escape':
        ctx.select(null);
        return;
      case 'ArrowLeft':
      case 'ArrowRight':
      case 'ArrowUp':
      case 'ArrowDown': {
        if (state.selected === null) return;
        e.preventDefault();
        const step = e.shiftKey ? 10 : 1;
        const dx = e.key === 'ArrowLeft' ? -step : e.key === 'ArrowRight' ? step : 0;
        const dy = e.key === 'ArrowUp' ? -step : e.key === 'ArrowDown' ? step : 0;
        nudge(dx, dy);
        return;
      }
    }
  };

  const onKeyUp = (e: KeyboardEvent): void => {
    if (e.key.startsWith('Arrow') && nudging !== null) {
      nudging = null;
      store.endMerge();
    }
  };

  return {
    onKeyDown,
    onKeyUp,
    onBlur: () => {
      if (nudging === null) return;
      nudging = null;
      store.endMerge();
    },
  };
}
