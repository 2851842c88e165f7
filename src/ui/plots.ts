// The "Motion plots" section: s(t) and v(t) of the current motion with a marker at the present time.
// The curves are drawn into a cached layer when the series changes; each frame only blits it and draws
// the marker, and only when the marker moved.
import './plots.css';
import type { MotionSeries } from '../motion';
import { onFirstUse } from './onFirstUse';

/** Top of each plot's value axis: distance in px, speed in px/s. */
export interface PlotRange {
  distance: number;
  speed: number;
}

/**
 * The plot drawings the section uses (src/render's plots, passed in by main.ts). Sizes in CSS px; the
 * caller sets the device-pixel transform.
 */
export interface PlotsDrawing {
  /**
   * Draws the axes and the curves of `series` (or an empty frame for null) into a `width`×`height` box, with
   * a second series' curves when given.
   */
  drawPlotsStatic(
    ctx: CanvasRenderingContext2D,
    width: number,
    height: number,
    series: MotionSeries | null,
    second?: MotionSeries | null,
  ): void;
  /** Draws the markers at t s into the traversal over the static plots; `range` is plotRanges(series). */
  drawPlotsMarker(
    ctx: CanvasRenderingContext2D,
    width: number,
    height: number,
    series: MotionSeries,
    range: PlotRange,
    t: number,
    second?: MotionSeries | null,
  ): void;
  /** The value axes' tops for a series (and a second one drawn with it). */
  plotRanges(series: MotionSeries, second?: MotionSeries | null): PlotRange;
}

export interface Plots {
  /** The section element appended to the panel. */
  readonly element: HTMLElement;
  /** New curves: call when the profile, the path, the speed or the parameterisation changed. */
  setSeries(series: MotionSeries | null): void;
  /**
   * A second sprite's motion over the same traversal (the uniform-u car), drawn beside the first with its
   * own markers at the same time; null removes it. `label` names it in the note under the plots.
   */
  setSecond(series: MotionSeries | null, label?: string): void;
  /** Moves the marker to t s into the traversal (clamped to the series' duration). */
  setTime(t: number): void;
  /** Draws the plots `k` times as large (axes, labels, curves): 1, or more for lecture mode. */
  setScale(k: number): void;
  /** Stops watching the canvas size. */
  destroy(): void;
}

/**
 * Appends the "Motion plots" section to the panel (inside its body when there is one), drawn with what
 * `load` gives. The section is below the fold at start (and folded away on a phone), so the drawing is
 * loaded the first time the plots come on screen or have a motion to show; a load that fails is reported
 * through `say` and tried again on the next of those.
 */
export function setupPlots(root: HTMLElement, load: () => Promise<PlotsDrawing>, say: (text: string) => void): Plots {
  const section = document.createElement('section');
  section.className = 'pl-plots';
  const title = document.createElement('h2');
  title.id = 'pl-plots-title';
  title.textContent = 'Motion plots';
  section.setAttribute('aria-labelledby', title.id);
  const canvas = document.createElement('canvas');
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', 'Distance–time and speed–time plots');
  const note = document.createElement('p');
  const NOTE = 'One traversal; dashed: target speed.';
  note.textContent = NOTE;
  section.append(title, canvas, note);
  (root.querySelector('.pl-body') ?? root).append(section);

  const ctx = canvas.getContext('2d');
  const layer = document.createElement('canvas');
  const layerCtx = layer.getContext('2d');
  let series: MotionSeries | null = null;
  let second: MotionSeries | null = null;
  let range: PlotRange = { distance: 1, speed: 1 };
  let width = 0;
  let height = 0;
  let dpr = 1;
  let scale = 1;
  let time = 0;
  let staticDirty = true;
  let frameDirty = true;
  /** The drawing, once loaded. */
  let draw: PlotsDrawing | null = null;
  const loadDrawing = onFirstUse(load, 'The motion plots', say);
  const needDrawing = (): void => {
    if (draw) return;
    void loadDrawing().then((loaded) => {
      if (!loaded || draw) return;
      draw = loaded;
      if (series) range = draw.plotRanges(series, second);
      staticDirty = true;
      render();
    });
  };

  const render = (): void => {
    if (!draw || !ctx || !layerCtx || width <= 0 || height <= 0) return;
    if (staticDirty) {
      layerCtx.setTransform(dpr, 0, 0, dpr, 0, 0);
      draw.drawPlotsStatic(layerCtx, width, height, series, second);
      staticDirty = false;
    }
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    ctx.drawImage(layer, 0, 0);
    if (series) {
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      draw.drawPlotsMarker(ctx, width, height, series, range, time, second);
    }
    frameDirty = false;
  };

  const resize = (): void => {
    const box = canvas.getBoundingClientRect();
    dpr = (window.devicePixelRatio || 1) * scale;
    width = box.width / scale;
    height = box.height / scale;
    const w = Math.max(1, Math.round(width * dpr));
    const h = Math.max(1, Math.round(height * dpr));
    if (canvas.width !== w || canvas.height !== h) {
      canvas.width = layer.width = w;
      canvas.height = layer.height = h;
    }
    staticDirty = true;
    render();
  };
  // The observer's first report, after the page's first layout and before its first paint, sizes and draws
  // the plots: measuring here would lay the page out while it is still being built.
  const sizes = new ResizeObserver(resize);
  sizes.observe(canvas);
  const seen = new IntersectionObserver((entries) => {
    if (!entries.some((e) => e.isIntersecting)) return;
    seen.disconnect();
    needDrawing();
  });
  seen.observe(canvas);

  return {
    element: section,
    setSeries(next) {
      series = next && next.distance.length >= 2 && next.duration > 0 ? next : null;
      if (series && draw) range = draw.plotRanges(series, second);
      if (series) needDrawing();
      staticDirty = true;
      render();
    },
    setSecond(next, label) {
      second = next && next.distance.length >= 2 && next.duration > 0 ? next : null;
      if (series && draw) range = draw.plotRanges(series, second);
      note.textContent = second && label ? `${NOTE} ${label}` : NOTE;
      staticDirty = true;
      render();
    },
    setTime(t) {
      const next = Number.isFinite(t) ? t : 0;
      if (next === time && !frameDirty) return;
      time = next;
      render();
    },
    setScale(k) {
      if (!(k > 0) || k === scale) return;
      scale = k;
      resize();
    },
    destroy() {
      sizes.disconnect();
      seen.disconnect();
    },
  };
}
