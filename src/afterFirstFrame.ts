// What the page needs only once its first frame is drawn, in one chunk that main.ts imports after that
// frame, once the page has loaded and the main thread is idle: the playback (the animation state and its
// step: the sprite is not shown before the first Play), the sprite's drawing, the live readouts and the
// motion plots, "Show math", the compare section, the File section with autosave, share links and Recent,
// the "Selected point" group, the control points' stamping at screen resolution, the path model's parts (a
// moved point, a large path, the other curve kinds and arc-length methods) and the examples' documents. The
// first frame needs none of it: the panel's lower sections are below the fold, the "Selected point" group is
// hidden until a point is selected, the restored document is opened before (src/ui/restoreAutosave.ts), one
// that needs the stamping or the model's parts has them loaded before (main.ts), and an example chosen
// meanwhile waits for this chunk. startLater builds it all (main.ts's wiring, continued here so that the
// initial JavaScript does not carry it).
import type { Store } from './document';
import type { Restored } from './document/restoreSaved';
import { EXAMPLES, type Example } from './document/examples';
import type { EditorState } from './editor';
import {
  createAnimationState,
  isAnimating,
  restartAnimation,
  setHidden,
  setPlaying,
  stepAnimation,
  type AnimationState,
} from './motion';
import type { PathModel } from './path';
import { MODEL_PARTS, type ModelParts } from './path/modelParts';
import { drawSprite, useSnappedDots } from './render';
import { drawSnappedDots, NEAR_RECT, prepareSnappedDots } from './render/snappedDots';
import { createAnimationView, type AnimationView } from './ui/animationView';
import { setupCompare, type Compare } from './ui/compareSection';
import { setupExportMotion, type ExportMotionOptions } from './ui/exportMotion';
import { setupHeadingConvention } from './ui/headingConvention';
import { LECTURE_PLOT_SCALE } from './ui/lectureMode';
import { setupMathToggle, type MathToggle } from './ui/mathToggle';
import type { Panel } from './ui/panelTypes';
import { setupPersistence, type Persistence } from './ui/persistence';
import { setupPlots, type Plots } from './ui/plots';
import { createPointTcbGroup } from './ui/pointTcbGroup';

/** The parts built once the first frame is drawn: the playback and the lower panel. */
export interface Later {
  /** The playback's steps and the sprite's drawing, for main.ts's frame and commands. */
  readonly parts: {
    readonly setHidden: typeof setHidden;
    readonly setPlaying: typeof setPlaying;
    readonly restartAnimation: typeof restartAnimation;
    readonly stepAnimation: typeof stepAnimation;
    readonly isAnimating: typeof isAnimating;
    readonly drawSprite: typeof drawSprite;
    /**
     * After a frame: has the path model work out in idle time what a press on a large path needs
     * (PathModel.prepareDeferral), so that the press's own task stays short.
     */
    readonly prepareDeferral: () => void;
  };
  readonly animation: AnimationState;
  readonly plots: Plots;
  readonly animationView: AnimationView;
  readonly math: MathToggle;
  readonly compare: Compare;
  readonly persistence: Persistence;
}

/** What main.ts hands over to build the parts: its pieces, and what they tell it. */
export interface LaterDeps {
  readonly panelRoot: HTMLElement;
  readonly panel: Panel;
  readonly store: Store;
  readonly model: PathModel;
  readonly state: EditorState;
  readonly canvas: HTMLCanvasElement;
  /** The autosaved document as it was read, and whether the store took it. */
  readonly restored: Restored;
  readonly restoredOpened: boolean;
  /** What main.ts wrote under the autosave key on leaving the page before now (see PersistenceOptions). */
  readonly writtenBefore: string | null;
  /** Whether lecture mode is on: the plots then draw larger. */
  readonly lectureOn: boolean;
  /** A document came in from storage, a file or a link: main.ts frames it. */
  readonly onLoad: () => void;
  /** Installs the path model's parts (main.ts redraws a path held without its curve). */
  readonly useModelParts: (parts: ModelParts) => void;
  /** Hands the examples' documents to the "Example" select and the offer. */
  readonly useExamples: (examples: readonly Example[]) => void;
  /** CSS px per drawing px (2 in lecture mode). */
  readonly pixelScale: () => number;
  /** The canvas's view and size now, for the motion exports. */
  readonly canvasView: ExportMotionOptions['canvas'];
  /** The static layer must be rebuilt whole (the compare curves changed). */
  readonly invalidate: () => void;
  readonly requestRender: () => void;
  readonly onError: (error: unknown) => void;
}

/** Builds the parts, in the panel's order, and returns them. */
export function startLater(deps: LaterDeps): Later {
  const { panelRoot, panel, store, model, canvas, requestRender, onError } = deps;
  deps.useModelParts(MODEL_PARTS);
  deps.useExamples(EXAMPLES);
  useSnappedDots(drawSnappedDots, prepareSnappedDots, NEAR_RECT);
  const animation = createAnimationState();
  // A page never starts playing by itself, whether it opens empty or restores saved work: a reload looks
  // like a first visit, and an idle page stays still (WCAG 2.2.2) until the user presses Play.
  animation.started = true;
  // A page can load hidden (a background tab): the clock stands still until it is shown.
  setHidden(animation, document.hidden);
  // The ui pieces get their drawings from here: ui and render are peers.
  const plots = setupPlots(
    panelRoot,
    () => import('./render/drawPlots'),
    (text) => {
      panel.showMessage(text, 'error');
    },
  );
  if (deps.lectureOn) plots.setScale(LECTURE_PLOT_SCALE);
  panel.addPointGroup(createPointTcbGroup);
  const animationView = createAnimationView(panel, plots);
  // The heading convention beside the readouts, and "Show math" under them (the math view loads on first
  // use).
  const readoutsBox = panelRoot.querySelector<HTMLElement>('.pl-readouts');
  const headingOutput = readoutsBox?.querySelector<HTMLElement>('output[id^="pl-heading-"]');
  if (readoutsBox && headingOutput) setupHeadingConvention(readoutsBox, headingOutput, store);
  const math = setupMathToggle(readoutsBox ?? panelRoot, {
    store,
    model,
    editor: deps.state,
    animation,
    canvas,
    pixelScale: deps.pixelScale,
    requestRender,
    loadDrawing: () => import('./render/mathDrawing'),
    onError,
  });
  const compare = setupCompare(panelRoot, {
    store,
    model,
    plots,
    invalidate: deps.invalidate,
    requestRender,
    onError,
  });
  // Autosave, Recent, import, export and share links (a link in the URL opens now).
  const persistence = setupPersistence({
    root: panelRoot,
    store,
    canvas,
    panel,
    restored: deps.restored,
    restoredOpened: deps.restoredOpened,
    writtenBefore: deps.writtenBefore,
    // Loaded on first use: the initial bundle stays small.
    exportSvg: async (doc) => (await import('./render/exportSvg')).exportSvg(doc),
    onLoad: deps.onLoad,
  });
  // Video, keyframes and CSS animation exports, in the File section; their code loads on first use.
  setupExportMotion({
    section: persistence.section,
    store,
    model,
    canvas: deps.canvasView,
    load: () => import('./render/motionExports'),
    say: (text, level) => {
      panel.showMessage(text, level);
    },
  });
  /** Whether an idle callback for prepareDeferral is asked for. */
  let asked = false;
  const prepareDeferral = (): void => {
    if (asked || typeof requestIdleCallback !== 'function') return;
    asked = true;
    requestIdleCallback((deadline) => {
      asked = false;
      // A millisecond kept for what else the idle period holds.
      if (!model.prepareDeferral(() => deadline.timeRemaining() > 1)) prepareDeferral();
    });
  };
  const parts = { setHidden, setPlaying, restartAnimation, stepAnimation, isAnimating, drawSprite, prepareDeferral };
  return { parts, animation, plots, animationView, math, compare, persistence };
}
