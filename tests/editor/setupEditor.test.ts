import { describe, expect, it, onTestFinished, vi } from 'vitest';
import { createStore, EMPTY_DOCUMENT } from '../../src/document';
import { createEditorState } from '../../src/editor/editorState';
import { setupEditor } from '../../src/editor/setupEditor';
import { ListenerLedger } from './listenerLedger';

/** A canvas stand-in: listeners and a style are all setupEditor touches until an event arrives. */
class FakeCanvas extends ListenerLedger {
  readonly style = { cursor: '' };
}

function editorOn(canvas: FakeCanvas, keys: ListenerLedger) {
  const store = createStore(EMPTY_DOCUMENT);
  const editor = setupEditor(canvas as unknown as HTMLCanvasElement, {
    store,
    model: { samples: new Float64Array(0) },
    state: createEditorState(),
    keyTarget: keys as unknown as Window,
    size: () => ({ width: 800, height: 600 }),
    requestRender: () => undefined,
    onError: (error) => {
      throw error;
    },
  });
  return { editor, store };
}

describe('setupEditor', () => {
  it('listens for the pointer, wheel and context menu on the canvas and for keys on the window', () => {
    const canvas = new FakeCanvas();
    const keys = new ListenerLedger();
    editorOn(canvas, keys);
    expect(canvas.added.sort()).toEqual(
      ['blur', 'contextmenu', 'focus', 'pointercancel', 'pointerdown', 'pointermove', 'pointerup', 'wheel'].sort(),
    );
    expect(keys.added.sort()).toEqual(['blur', 'keydown', 'keyup']);
    expect(canvas.style.cursor).toBe('crosshair');
  });

  it('destroy removes every listener it added, the context menu one included', () => {
    const canvas = new FakeCanvas();
    const keys = new ListenerLedger();
    const { editor } = editorOn(canvas, keys);
    expect(canvas.liveTypes()).toContain('contextmenu');
    editor.destroy();
    expect(canvas.liveTypes()).toEqual([]);
    expect(keys.liveTypes()).toEqual([]);
  });

  it('after destroy a right click keeps its menu and Ctrl+Z does not undo', () => {
    const canvas = new FakeCanvas();
    const keys = new ListenerLedger();
    const { editor, store } = editorOn(canvas, keys);
    const menu = new Event('contextmenu', { cancelable: true });
    canvas.dispatchEvent(menu);
    expect(menu.defaultPrevented).toBe(true);

    store.commit({ ...EMPTY_DOCUMENT, points: [{ x: 1, y: 2 }] });
    editor.destroy();
    const after = new Event('contextmenu', { cancelable: true });
    canvas.dispatchEvent(after);
    expect(after.defaultPrevented).toBe(false);
    const undo = Object.assign(new Event('keydown', { cancelable: true }), { key: 'z', ctrlKey: true });
    keys.dispatchEvent(undo);
    expect(store.doc.points).toHaveLength(1);
  });

  it('keys pressed before the keyboard chunk has loaded are handled once it has, in order', async () => {
    const canvas = new FakeCanvas();
    const keys = new ListenerLedger();
    const { store } = editorOn(canvas, keys);
    // The keys ask whether an event came from inside a dialog; Node has no DOM classes.
    vi.stubGlobal('Element', function Element() {});
    vi.stubGlobal('HTMLElement', function HTMLElement() {});
    onTestFinished(() => {
      vi.unstubAllGlobals();
    });
    store.commit({ ...EMPTY_DOCUMENT, points: [{ x: 1, y: 2 }] });
    store.commit({
      ...EMPTY_DOCUMENT,
      points: [
        { x: 1, y: 2 },
        { x: 3, y: 4 },
      ],
    });
    const key = (init: object) => Object.assign(new Event('keydown', { cancelable: true }), init);
    // Undo twice, then redo once: the end state depends on the order.
    keys.dispatchEvent(key({ key: 'z', ctrlKey: true }));
    keys.dispatchEvent(key({ key: 'z', ctrlKey: true }));
    keys.dispatchEvent(key({ key: 'y', ctrlKey: true }));
    expect(store.doc.points).toHaveLength(2);
    await vi.waitFor(() => {
      expect(store.doc.points).toHaveLength(1);
    });
    expect(store.canRedo).toBe(true);
  });
});
