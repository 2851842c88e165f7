import type { Store } from './document';
import type { EditorState } from './editor';
import type { AnimationState } from './motion';
import type { HiddenBox, PathModel } from './path';
import { CURVE_TOLERANCE_PX, curveTolerance } from './render/curveTolerance';
import { drawMarkers } from './render/drawMarkers';
import { dotStamp } from './render/dotStamp';
import type { drawSnappedDots } from './render/snappedDots';
import { THEME } from './render/theme';
import type { Point } from './spline';
import { screenBudget } from './render/screenBudget';
import { staging } from './render/staticLayer';

/**
 * `window.__pathlab`: what the browser tests (tests/e2e) and `npm run bench:browser` read and drive — the
 * document, the geometry, the view, the animation state and the work per frame. It exists only in the test
 * build (`vite build --mode test`); the product bundle has none of it. Not an API for users.
 */
export interface PathlabHook extends FrameLog {
  readonly store: Store;
  readonly model: PathModel;
  readonly state: EditorState;
  /** The car's animation state as last stepped. */
  readonly animation: Readonly<AnimationState>;
  /** The uniform-u car's animation state ("Uniform-u car" in the Compare section), stepped while it is on. */
  readonly compareAnimation: Readonly<AnimationState>;
  /** How many times the static layer was redrawn. */
  staticRebuilds(): number;
  /** Whether the static layer's redraw is spread over frames and not done yet (staticLayer.ts's `pending`). */
  staticPending(): boolean;
  /** The static layer's hidden test for the markers (StaticLayer.hiddenMarkers), as the path model was given it. */
  staticHidden(): HiddenBox | null;
  /** Asks the loop for a frame (a test that changed the animation state by hand, say). */
  requestRender(): void;
  /** drawMarkers itself, for tests that draw markers onto a canvas of their own. */
  readonly drawMarkers: typeof drawMarkers;
  /**
   * drawSnappedDots with the app's control-point stamp at `dpr` (its chunk loaded first), every point kept, for
   * tests that stamp points onto a canvas of their own.
   */
  readonly stampPoints: (
    ctx: OffscreenCanvasRenderingContext2D,
    points: readonly Point[],
    dpr: number,
    range?: Parameters<typeof drawSnappedDots>[7],
  ) => Promise<void>;
}

async function stampPoints(...[ctx, points, dpr, range]: Parameters<PathlabHook['stampPoints']>): Promise<void> {
  const { drawSnappedDots } = await import('./render/snappedDots');
  const dot = dotStamp(THEME.pointRadius, THEME.point, THEME.pointStroke, 1.5, dpr);
  drawSnappedDots(ctx, points, () => true, dot, dpr, false, undefined, range);
}

declare global {
  interface Window {
    __pathlab?: PathlabHook;
  }
}

/** Whether this is the test build: a constant, so the product build drops every use of the hook. */
export const TEST_BUILD = import.meta.env.MODE === 'test';

/** The work per frame the benchmarks read. */
export interface FrameLog {
  /**
   * Work per frame, ms (rAF callback start to end of drawing), the most recent frames last: at least the
   * last FRAME_LOG frames, at most 2 × FRAME_LOG (trimmed by half at a time, so the copy happens once per
   * FRAME_LOG frames). Emptied by setting its length to 0.
   */
  readonly frameTimes: number[];
  /**
   * flush: rasterise each frame before its time is taken (a 1-pixel read-back), for benchmarks. exactCurve:
   * stroke every sample of the curve (no simplification), the reference the picture tests compare with.
   * exactDrawing: draw everything one by one, on the canvas or not (no screen budget, screenBudget.ts).
   * spreadAfterMs: how long a large document's redraw may take before the next is spread over frames
   * (staticLayer.ts's `staging`). patchPress: whether a press on a large document, and the end of its drag,
   * redraw only what its point's region changes (`staging.patch`), rather than the whole layer.
   * spreadCurveSamples: beyond how many samples a spread redraw draws the curve and the markers in slices
   * (`staging.curveSamples`); spreadSlice: those slices' size and how long an update draws them for
   * (`staging.slice`, changed in place).
   */
  readonly frameOptions: {
    flush: boolean;
    exactCurve: boolean;
    exactDrawing: boolean;
    spreadAfterMs: number;
    patchPress: boolean;
    spreadCurveSamples: number;
    readonly spreadSlice: { ms: number; segments: number; markers: number };
  };
}

const FRAME_LOG = 5000;
const log: FrameLog = {
  frameTimes: [],
  frameOptions: {
    flush: false,
    get exactCurve() {
      return curveTolerance.devicePx === 0;
    },
    set exactCurve(exact: boolean) {
      curveTolerance.devicePx = exact ? 0 : CURVE_TOLERANCE_PX;
    },
    get exactDrawing() {
      return !screenBudget.on;
    },
    set exactDrawing(exact: boolean) {
      screenBudget.on = !exact;
    },
    get spreadAfterMs() {
      return staging.ms;
    },
    set spreadAfterMs(ms: number) {
      staging.ms = ms;
    },
    get patchPress() {
      return staging.patch;
    },
    set patchPress(on: boolean) {
      staging.patch = on;
    },
    get spreadCurveSamples() {
      return staging.curveSamples;
    },
    set spreadCurveSamples(n: number) {
      staging.curveSamples = n;
    },
    spreadSlice: staging.slice,
  },
};

/**
 * Ends a frame that started at `start` (performance.now()): with `flush`, a 1-pixel read-back first makes
 * the browser rasterise the frame's drawing (canvas drawing is otherwise deferred to the compositor), then
 * the frame's work is logged.
 */
export function endFrame(ctx: CanvasRenderingContext2D, start: number): void {
  if (log.frameOptions.flush) ctx.getImageData(0, 0, 1, 1);
  const times = log.frameTimes;
  times.push(performance.now() - start);
  if (times.length >= 2 * FRAME_LOG) times.splice(0, times.length - FRAME_LOG);
}

/** Publishes the hook, with the frame log, on `window`. */
export function installTestHook(hook: Omit<PathlabHook, keyof FrameLog | 'drawMarkers' | 'stampPoints'>): void {
  window.__pathlab = { ...hook, ...log, drawMarkers, stampPoints };
}
