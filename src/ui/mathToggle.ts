// The "Show math" checkbox. The math view itself (src/ui/mathView.ts) and its drawings load with a dynamic
// import() the first time the box is checked, so the initial JavaScript carries only this switch.
import type { Store } from '../document';
import type { EditorState } from '../editor';
import type { AnimationState } from '../motion';
import type { PathModel } from '../path';
import { checkboxControl } from './controls';
import type { MathDrawing, MathView } from './mathView';

/** What the math view reads and calls. */
export interface MathDeps {
  readonly store: Store;
  readonly model: PathModel;
  readonly editor: EditorState;
  /** The car's animation state, as last stepped. */
  readonly animation: Readonly<AnimationState>;
  /** The path editor's canvas: hovering along the curve there scrubs u while paused. */
  readonly canvas: HTMLCanvasElement;
  /** CSS px per drawing px on that canvas (2 in lecture mode). */
  pixelScale(): number;
  requestRender(): void;
  /** Loads the canvas drawings the view uses (src/render's math drawings, passed in by main.ts). */
  loadDrawing(): Promise<MathDrawing>;
  onError(error: unknown): void;
}

export interface MathToggle {
  /**
   * Brings the open math view up to date with the stepped animation (DOM only where a value changed) and
   * draws its marks on the canvas (world transform set; `scale` = screen px per world px). Nothing while
   * the view is closed or still loading.
   */
  frame(ctx: CanvasRenderingContext2D, scale: number): void;
  destroy(): void;
}

/** Places the "Show math" checkbox after `anchor` (the readouts); the view opens under it. */
export function setupMathToggle(anchor: HTMLElement, deps: MathDeps): MathToggle {
  const toggle = checkboxControl('Show math');
  toggle.row.classList.add('pl-math-toggle');
  anchor.after(toggle.row);
  let view: MathView | null = null;
  let loading = false;
  const onChange = (): void => {
    const open = toggle.input.checked;
    if (view) {
      view.setOpen(open);
      deps.requestRender();
      return;
    }
    if (!open || loading) return;
    loading = true;
    Promise.all([import('./mathView'), deps.loadDrawing()])
      .then(([module, drawing]) => {
        view = module.createMathView(toggle.row, deps, drawing);
        view.setOpen(toggle.input.checked);
        deps.requestRender();
      })
      .catch((error: unknown) => {
        loading = false;
        toggle.input.checked = false;
        deps.onError(error);
      });
  };
  toggle.input.addEventListener('change', onChange);
  return {
    frame(ctx, scale) {
      view?.frame(ctx, scale);
    },
    destroy() {
      toggle.input.removeEventListener('change', onChange);
      view?.destroy();
    },
  };
}
