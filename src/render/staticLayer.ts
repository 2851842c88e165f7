import type { View } from '../view';
import { setScreenTransform, setWorldTransform, type Ctx2D } from './context';
import { drawGrid } from './drawGrid';
import { drawHint, drawPath, type LiveRegion, type PathLayers, type PathPicture } from './drawPath';
import { THEME } from './theme';

/** Everything the static layer shows. */
export interface StaticScene {
  /** Grows whenever what the layer shows changes: the path outside the live region, or a setting. */
  readonly version: number;
  readonly picture: PathPicture;
  readonly view: View;
  /** Canvas size, CSS px, and device px per CSS px. */
  readonly width: number;
  readonly height: number;
  readonly dpr: number;
  /** Shown centred when there is no point yet. */
  readonly hint: string;
  /** Left out of the layer, for the frame to draw on top (a point being dragged); null: everything. */
  readonly live: LiveRegion | null;
  /**
   * Drawn after the grid and before the path, with the world transform set (`scale`: the view's zoom): other
   * curves on the same points. A change to what it draws must come with a new `version`.
   */
  readonly underlay?: ((ctx: Ctx2D, scale: number) => void) | null;
}

export interface StaticLayer {
  /** Redraws the offscreen layer only if the version, the view or the size differ from last time. */
  update(scene: StaticScene): boolean;
  /** Copies the layer onto `ctx` (device px, identity transform). */
  blit(ctx: Ctx2D): void;
  /**
   * Whether the layer is split in two (while a live region is left out and the markers are spread along
   * the whole path, so that they all move): `blit` then holds grid, polygon and curve, and `blitPoints`
   * the control points, so that the frame can draw all the markers between the two.
   */
  readonly split: boolean;
  /** Copies the points layer onto `ctx` when split (a no-op otherwise). */
  blitPoints(ctx: Ctx2D): void;
  /** How many times the layer was redrawn (for tests and benchmarks). */
  readonly rebuilds: number;
}

const LINES: PathLayers = { lines: true, markers: false, points: false };
const POINTS: PathLayers = { lines: false, markers: false, points: true };

/**
 * The cached background: grid, polygon, curve, markers and points, drawn to an offscreen canvas and
 * redrawn only when its version, the view, the size or the live region change.
 */
export function createStaticLayer(): StaticLayer {
  const canvas = new OffscreenCanvas(1, 1);
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('Pathlab: this browser gives no offscreen 2D canvas context');
  const pointsCanvas = new OffscreenCanvas(1, 1);
  const pointsCtx = pointsCanvas.getContext('2d');
  if (!pointsCtx) throw new Error('Pathlab: this browser gives no offscreen 2D canvas context');
  /** What the layer was last drawn for (copied, so the caller may reuse one scene record). */
  const last = {
    drawn: false,
    version: 0,
    view: null as View | null,
    width: 0,
    height: 0,
    dpr: 0,
    live: null as LiveRegion | null,
  };
  let rebuilds = 0;
  let split = false;

  return {
    get rebuilds() {
      return rebuilds;
    },
    get split() {
      return split;
    },
    update(scene) {
      if (
        last.drawn &&
        last.version === scene.version &&
        last.view === scene.view &&
        last.width === scene.width &&
        last.height === scene.height &&
        last.dpr === scene.dpr &&
        last.live === scene.live
      ) {
        return false;
      }
      const w = Math.max(1, Math.round(scene.width * scene.dpr));
      const h = Math.max(1, Math.round(scene.height * scene.dpr));
      if (canvas.width !== w || canvas.height !== h) {
        canvas.width = w;
        canvas.height = h;
      }
      ctx.setTransform(1, 0, 0, 1, 0, 0);
      ctx.fillStyle = THEME.background;
      ctx.fillRect(0, 0, w, h);
      setScreenTransform(ctx, scene.dpr);
      drawGrid(ctx, scene.view, scene.width, scene.height);
      if (scene.picture.points.length === 0) drawHint(ctx, scene.hint, scene.width, scene.height);
      setWorldTransform(ctx, scene.view, scene.dpr);
      scene.underlay?.(ctx, scene.view.scale);
      const pic = scene.picture;
      const part = scene.live ? ({ kind: 'except', live: scene.live } as const) : ({ kind: 'all' } as const);
      split = scene.live !== null && pic.markersAlongPath && pic.showMarkers && pic.markers.length > 0;
      drawPath(ctx, pic, scene.view.scale, scene.dpr, part, split ? LINES : undefined);
      if (split) {
        if (pointsCanvas.width !== w || pointsCanvas.height !== h) {
          pointsCanvas.width = w;
          pointsCanvas.height = h;
        }
        pointsCtx.setTransform(1, 0, 0, 1, 0, 0);
        pointsCtx.clearRect(0, 0, w, h);
        setWorldTransform(pointsCtx, scene.view, scene.dpr);
        drawPath(pointsCtx, pic, scene.view.scale, scene.dpr, part, POINTS);
      }
      last.drawn = true;
      last.version = scene.version;
      last.view = scene.view;
      last.width = scene.width;
      last.height = scene.height;
      last.dpr = scene.dpr;
      last.live = scene.live;
      rebuilds++;
      return true;
    },
    blit(target) {
      target.setTransform(1, 0, 0, 1, 0, 0);
      target.drawImage(canvas, 0, 0);
    },
    blitPoints(target) {
      if (!split) return;
      target.setTransform(1, 0, 0, 1, 0, 0);
      target.drawImage(pointsCanvas, 0, 0);
    },
  };
}
