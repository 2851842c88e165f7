import { addPoint, deletePoint, movePoint } from '../document';
import { screen, toWorld, world } from '../view';
import { pointAnnouncement, type EditorContext } from './editorContext';
import { isTypingTarget } from './isTypingTarget';

export interface EditorKeys {
  readonly onKeyDown: (e: KeyboardEvent) => void;
  readonly onKeyUp: (e: KeyboardEvent) => void;
  /** The window lost focus: a run of nudges ends without a keyup. */
  readonly onBlur: () => void;
  /** The canvas got focus: from the keyboard, the keyboard cursor shows. */
  readonly onCanvasFocus: () => void;
  /** The canvas lost focus: the keyboard cursor hides. */
  readonly onCanvasBlur: () => void;
}

/** How far an arrow key moves the keyboard cursor, world px (with Shift: CURSOR_STEP_FAR). */
export const CURSOR_STEP = 10;
export const CURSOR_STEP_FAR = 50;

/**
 * The editor's keyboard shortcuts: Delete/Backspace deletes the selected point; Escape clears the
 * selection; Ctrl/Cmd+Z undoes, Ctrl/Cmd+Shift+Z and Ctrl+Y redo; arrow keys nudge the selected point by
 * 1 world px (Shift: 10), one undo step per run of presses; Space plays and pauses while the canvas has
 * the focus (panning is a drag on empty canvas or with the middle button); `?` opens the help. An open
 * modal dialog owns the keys. With the canvas focused from the keyboard a cursor shows: Enter adds a point
 * there, `[` and `]` select the previous and next point (the cursor follows), and with no point selected
 * the arrows move the cursor (CURSOR_STEP, Shift: CURSOR_STEP_FAR). Tab is left alone, so focus moves on
 * out of the canvas.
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
    if (!ctx.apply(() => movePoint(doc, index, world(p.x + dx, p.y + dy)), { merge: nudging })) return;
    const moved = store.doc.points[index];
    if (moved && state.cursor) state.cursor = { x: moved.x, y: moved.y };
    ctx.announceSelection();
  };

  const say = (text: string): void => {
    ctx.deps.announce?.(text);
  };
  const cursorText = (): string =>
    state.cursor ? `Cursor at (${Math.round(state.cursor.x)}, ${Math.round(state.cursor.y)})` : '';

  /** Shows the keyboard cursor (at the selected point, or the middle of the canvas) if it is hidden. */
  const showCursor = (): void => {
    if (state.cursor) return;
    const p = state.selected === null ? undefined : store.doc.points[state.selected];
    if (p) state.cursor = { x: p.x, y: p.y };
    else {
      const { width, height } = ctx.deps.size();
      const c = toWorld(state.view, screen(width / 2, height / 2));
      state.cursor = { x: c.x, y: c.y };
    }
    ctx.deps.requestRender();
  };

  /** The keys that only mean something on the focused canvas; true when `e` was one of them. */
  const canvasKey = (e: KeyboardEvent): boolean => {
    const n = store.doc.points.length;
    switch (e.key) {
      case 'Enter': {
        showCursor();
        const at = state.cursor!;
        const doc = store.doc;
        e.preventDefault();
        if (!ctx.apply(() => addPoint(doc, world(at.x, at.y)))) return true;
        const index = store.doc.points.length - 1;
        ctx.select(index);
        say(`Added ${pointAnnouncement(index, store.doc.points.length, store.doc.points[index]!)}`);
        return true;
      }
      case '[':
      case ']': {
        e.preventDefault();
        showCursor();
        if (n === 0) {
          say('No points yet: Enter adds one at the cursor.');
          return true;
        }
        const forward = e.key === ']';
        const from = state.selected;
        const next = from === null ? (forward ? 0 : n - 1) : (from + (forward ? 1 : n - 1)) % n;
        ctx.select(next);
        if (from === next) ctx.announceSelection();
        return true;
      }
      case 'ArrowLeft':
      case 'ArrowRight':
      case 'ArrowUp':
      case 'ArrowDown': {
        if (state.selected !== null) return false;
        e.preventDefault();
        showCursor();
        const step = e.shiftKey ? CURSOR_STEP_FAR : CURSOR_STEP;
        const c = state.cursor!;
        const dx = e.key === 'ArrowLeft' ? -step : e.key === 'ArrowRight' ? step : 0;
        const dy = e.key === 'ArrowUp' ? -step : e.key === 'ArrowDown' ? step : 0;
        state.cursor = { x: c.x + dx, y: c.y + dy };
        say(cursorText());
        ctx.deps.requestRender();
        return true;
      }
      default:
        return false;
    }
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
    if (e.target === ctx.canvas && !e.altKey && canvasKey(e)) return;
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
        if (ctx.apply(() => deletePoint(doc, index))) {
          ctx.select(null);
          const n = store.doc.points.length;
          say(`Deleted point ${index + 1}; ${n === 1 ? '1 point' : `${n} points`} left.`);
        }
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
    onCanvasFocus: () => {
      if (ctx.focusFromPointer || !ctx.canvas.matches(':focus-visible')) return;
      showCursor();
      say(`${cursorText()}. Enter adds a point, [ and ] select points, arrows move the cursor or the selected point.`);
    },
    onCanvasBlur: () => {
      if (state.cursor === null) return;
      state.cursor = null;
      ctx.deps.requestRender();
    },
  };
}
