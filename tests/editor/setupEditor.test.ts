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
    model: { samples: new Float64Array(0), spline: { coefficients: new Float64Array(0) } },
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
      [
        'blur',
        'contextmenu',
        'focus',
        'pointercancel',
        'pointerdown',
        'pointermove',
        'pointerover',
        'pointerup',
        'wheel',
      ].sort(),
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

  it('a click made before the pointer chunk has loaded adds its point once it has, though its pointer is up', async () => {
    // What the gestures touch on a press: the canvas's box, focus and pointer capture. The pointer is up
    // by the time the press is handed over, so capturing it throws as a browser does (NotFoundError).
    class PressCanvas extends FakeCanvas {
      captures = 0;
      getBoundingClientRect() {
        return { left: 10, top: 20, width: 800, height: 600 };
      }
      focus() {}
      setPointerCapture() {
        this.captures++;
        throw new Error('NotFoundError: no active pointer with this id');
      }
      hasPointerCapture() {
        return false;
      }
      releasePointerCapture() {}
    }
    const canvas = new PressCanvas();
    const { store } = editorOn(canvas, new ListenerLedger());
    const pointer = (type: string, init: object) =>
      Object.assign(new Event(type, { cancelable: true }), {
        pointerId: 1,
        pointerType: 'mouse',
        button: 0,
        altKey: false,
        ...init,
      });
    // A hover move with nothing pressed has nothing to continue; then a click at (110, 220) on the page.
    canvas.dispatchEvent(pointer('pointermove', { clientX: 50, clientY: 50 }));
    canvas.dispatchEvent(pointer('pointerdown', { clientX: 110, clientY: 220 }));
    canvas.dispatchEvent(pointer('pointerup', { clientX: 110, clientY: 220 }));
    expect(store.doc.points).toHaveLength(0);
    await vi.waitFor(() => {
      expect(store.doc.points).toHaveLength(1);
    });
    expect(canvas.captures).toBe(1);
    // The default view maps canvas px to world px one to one.
    expect(store.doc.points[0]).toEqual({ x: 100, y: 200 });
  });
});
