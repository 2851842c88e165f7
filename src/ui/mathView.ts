// The math view: P(u) = U·M·B of the segment under the car (while playing) or under the pointer or the
// u slider (while paused), with the basis functions, the joint continuity of the selected point and the
// curvature comb. Loaded on first use by mathToggle.ts. Each frame reads the stepped animation state and
// writes the DOM only where a value changed; the tables change only with the segment or the curve.
// The spline's math-view modules come from their files, not the folder index (see src/spline/index.ts).
import { basisFor } from '../spline/bases';
import { blendingWeights, hasFixedMatrix } from '../spline/basisMatrix';
import { curvatureComb } from '../spline/curvature';
import { jointAtPoint, jointContinuity } from '../spline/jointContinuity';
import { segmentForm, type SegmentForm } from '../spline/segmentForm';
import type { WindowPoint } from '../spline/segmentWindow';
import type { Point } from '../spline/types';
import { CONTINUITY_TEXT, factorText, fixed, matrixEntry, subscript, windowLabel } from './mathFormat';
import { nearestPlace, type CurvePlace } from './mathScrub';
import type { MathDeps } from './mathToggle';
import { WINDOW_SLOTS } from '../render/windowSlots';
import { createMathDom, writeCell, writeText } from './mathViewDom';

/** What the view marks on the path canvas, world px (src/render/mathOverlay draws it). */
export interface MathMarks {
  readonly segment: Float64Array | null;
  readonly window: readonly WindowPoint[] | null;
  readonly point: Point | null;
  readonly comb: Float64Array | null;
  readonly combTeeth: number;
}

/** The drawings the view uses: src/render's mathOverlay and drawBasisPlot, passed in by main.ts. */
export interface MathDrawing {
  drawMathOverlay(ctx: CanvasRenderingContext2D, marks: MathMarks, scale: number): void;
  drawBasisPlot(
    ctx: CanvasRenderingContext2D,
    width: number,
    height: number,
    matrix: ArrayLike<number>,
    range: readonly [number, number],
  ): void;
  drawBasisMarker(
    ctx: CanvasRenderingContext2D,
    width: number,
    height: number,
    matrix: ArrayLike<number>,
    range: readonly [number, number],
    u: number,
  ): void;
  basisPlotRange(matrix: ArrayLike<number>): [number, number];
}

export interface MathView {
  setOpen(open: boolean): void;
  frame(ctx: CanvasRenderingContext2D, scale: number): void;
  destroy(): void;
}

const COMB_TEETH = 16;
/** Comb tooth length per unit curvature, px²: a bend of radius 100 px gets a 15 px tooth. */
const COMB_SCALE = 1500;
/** How near the curve the pointer must be to scrub, screen px. */
const SCRUB_RADIUS = 14;

/** Builds the region after `anchor` and wires the pointer, the slider and the comb checkbox. */
export function createMathView(anchor: HTMLElement, deps: MathDeps, drawing: MathDrawing): MathView {
  const dom = createMathDom();
  anchor.after(dom.region);
  const listening = new AbortController();
  const signal = listening.signal;
  let open = false;

  /** The place a pause scrubs to (pointer or slider); null: follow the car. */
  let scrub: CurvePlace | null = null;
  const hovered: CurvePlace = { segment: 0, u: 0 };
  let wasPlaying = false;

  // What the DOM shows, to skip unchanged work.
  /** The path version, segment and settings the tables show (-1: nothing shown, −2: the empty state). */
  let formVersion = -1;
  let formSegment = -1;
  let formSettings: unknown = null;
  let form: SegmentForm | null = null;
  let shownU = Number.NaN;
  let jointVersion = -1;
  let jointSelected: number | null = -1;
  let combVersion = -1;
  let comb: Float64Array | undefined;
  const weights = new Float64Array(4);
  const point = { x: 0, y: 0 };
  let plotRange: [number, number] = [0, 1];
  let plotLayer: HTMLCanvasElement | null = null;
  /** The plot's CSS size, from a ResizeObserver (reading the layout each frame would force it). */
  let plotWidth = 0;
  let plotHeight = 0;
  let plotSized = false;
  const plotObserver = new ResizeObserver((entries) => {
    const box = entries[entries.length - 1]!.contentRect;
    plotWidth = box.width;
    plotHeight = box.height;
    plotSized = false;
    shownU = Number.NaN;
    deps.requestRender();
  });
  plotObserver.observe(dom.plot);

  const place = (): CurvePlace | null => {
    const a = deps.animation;
    const n = deps.model.spline.segmentCount;
    if (n === 0) return null;
    const playing = a.clock.playing && a.visible;
    if (playing && !wasPlaying) scrub = null;
    wasPlaying = playing;
    const p = playing || !scrub ? a.where : scrub;
    hovered.segment = Math.min(Math.max(p.segment, 0), n - 1);
    hovered.u = Math.min(Math.max(p.u, 0), 1);
    return hovered;
  };

  // --- pointer scrubbing while paused: hovering (or dragging) along the curve
  deps.canvas.addEventListener(
    'pointermove',
    (event) => {
      if (!open || deps.animation.clock.playing) return;
      const doc = deps.store.doc;
      const view = deps.editor.view;
      const rect = deps.canvas.getBoundingClientRect();
      const k = deps.pixelScale();
      const x = ((event.clientX - rect.left) / k - view.offsetX) / view.scale;
      const y = ((event.clientY - rect.top) / k - view.offsetY) / view.scale;
      const model = deps.model;
      const found = nearestPlace(model.spline, model.samples, doc.settings.grain, x, y, SCRUB_RADIUS / view.scale);
      if (!found) return;
      scrub = { segment: found.segment, u: found.u };
      deps.requestRender();
    },
    { signal },
  );
  dom.slider.addEventListener(
    'input',
    () => {
      scrub = { segment: hovered.segment, u: Number(dom.slider.value) };
      deps.requestRender();
    },
    { signal },
  );
  dom.comb.addEventListener(
    'change',
    () => {
      deps.requestRender();
    },
    { signal },
  );

  function showForm(segment: number): void {
    const doc = deps.store.doc;
    const s = doc.settings;
    if (formVersion === deps.model.version && formSegment === segment && formSettings === s) return;
    formVersion = deps.model.version;
    formSegment = segment;
    formSettings = s;
    const spline = deps.model.spline;
    const previous = form;
    form = segmentForm(spline, doc.points, s, segment);
    shownU = Number.NaN;
    writeCell(dom.segment, `${segment + 1} of ${spline.segmentCount}`, String(segment));
    if (!form) return;
    const m = form.matrix;
    for (let i = 0; i < 16; i++) writeCell(dom.matrix[i]!, matrixEntry(m[i]!), String(m[i]));
    const factor = form.fixed ? factorText(basisFor(s.kind, s.tension).divisor) : '';
    writeText(
      dom.matrixNote,
      !form.fixed
        ? hasFixedMatrix(s.kind)
          ? 'This leftover Bézier piece is not a full cubic window: shown is its own form, M the Bernstein matrix and B its exact cubic Bézier points from its coefficients.'
          : 'This kind has no one fixed matrix: shown is this segment’s own form, M the Bernstein matrix and B its exact cubic Bézier points from its power-basis coefficients.'
        : factor
          ? `Decimal entries: the textbook ${factor}·[…] with ${factor} multiplied in.`
          : 'Decimal entries of the textbook matrix.',
    );
    form.window.forEach((w, slot) => {
      const row = dom.windowRows[slot]!;
      writeText(row.head, windowLabel(w, slot, s.ends));
      writeCell(row.x, fixed(w.x, 3), String(w.x));
      writeCell(row.y, fixed(w.y, 3), String(w.y));
    });
    const k = spline.coefficients;
    for (let r = 0; r < 4; r++) {
      for (let axis = 0; axis < 2; axis++) {
        const v = k[8 * segment + 4 * axis + r]!;
        writeCell(dom.coefficients[2 * r + axis]!, fixed(v, 3), String(v));
      }
    }
    if (!previous || previous.matrix.some((v, i) => v !== m[i])) redrawPlot();
  }

  function redrawPlot(): void {
    if (!form) return;
    const m = form.matrix;
    plotRange = drawing.basisPlotRange(m);
    plotLayer ??= document.createElement('canvas');
    plotSized = false;
    sizePlot();
    writeLegend(m);
  }

  /** Sizes the plot canvas and its cached layer to the CSS box, and draws the curves into the layer. */
  function sizePlot(): void {
    if (!form || !plotLayer) return;
    if (plotSized || plotWidth === 0) return;
    plotSized = true;
    const dpr = window.devicePixelRatio || 1;
    for (const c of [dom.plot, plotLayer]) {
      c.width = Math.round(plotWidth * dpr);
      c.height = Math.round(plotHeight * dpr);
    }
    const ctx = plotLayer.getContext('2d');
    if (!ctx) return;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    drawing.drawBasisPlot(ctx, plotWidth, plotHeight, form.matrix, plotRange);
    shownU = Number.NaN;
  }

  function writeLegend(m: Float64Array): void {
    let lowest = 0;
    const negative = new Set<number>();
    for (let k = 0; k <= 100; k++) {
      blendingWeights(m, k / 100, weights);
      for (let c = 0; c < 4; c++) {
        if (weights[c]! < -1e-12) negative.add(c);
        lowest = Math.min(lowest, weights[c]!);
      }
    }
    dom.legend.replaceChildren();
    for (let c = 0; c < 4; c++) {
      const span = document.createElement('span');
      const slot = WINDOW_SLOTS[c]!;
      span.style.color = slot.colour;
      span.textContent = `w${subscript(c)}`;
      dom.legend.append(span, ` (${slot.name})${c < 3 ? ', ' : ' '}`);
    }
    const below = [...negative].map((c) => `w${subscript(c)}`).join(' and ');
    dom.legend.append(
      'weigh W₀ … W₃. They sum to 1 for every u. ' +
        (negative.size > 0
          ? `${below} go negative (down to ${fixed(lowest, 4)}): the curve may leave the hull of its window.`
          : 'None goes negative: the curve stays in the convex hull of its window.'),
    );
  }

  function showU(u: number): void {
    if (!form || u === shownU) return;
    shownU = u;
    blendingWeights(form.matrix, u, weights);
    let x = 0;
    let y = 0;
    for (let i = 0; i < 4; i++) {
      x += weights[i]! * form.window[i]!.x;
      y += weights[i]! * form.window[i]!.y;
    }
    point.x = x;
    point.y = y;
    writeCell(dom.u, fixed(u, 6), String(u));
    writeCell(
      dom.weights,
      `${fixed(weights[0]!, 4)}, ${fixed(weights[1]!, 4)}, ${fixed(weights[2]!, 4)}, ${fixed(weights[3]!, 4)}`,
      `${weights[0]!},${weights[1]!},${weights[2]!},${weights[3]!}`,
    );
    writeCell(dom.point, `(${fixed(x, 2)}, ${fixed(y, 2)})`, `${x},${y}`);
    const slider = String(Math.round(u * 1000) / 1000);
    if (dom.slider.value !== slider) dom.slider.value = slider;
    sizePlot();
    const ctx = dom.plot.getContext('2d');
    if (!ctx || !plotLayer) return;
    const dpr = window.devicePixelRatio || 1;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, dom.plot.width, dom.plot.height);
    ctx.drawImage(plotLayer, 0, 0);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    drawing.drawBasisMarker(ctx, dom.plot.width / dpr, dom.plot.height / dpr, form.matrix, plotRange, u);
  }

  function showJoint(): void {
    const doc = deps.store.doc;
    const selected = deps.editor.selected;
    if (jointVersion === deps.model.version && jointSelected === selected) return;
    jointVersion = deps.model.version;
    jointSelected = selected;
    const spline = deps.model.spline;
    if (selected === null) {
      writeCell(dom.joint, '— (select a point)', '');
      return;
    }
    const joint = jointAtPoint(doc.points.length, spline.segmentCount, doc.settings, selected);
    if (!joint) {
      writeCell(dom.joint, `— (no joint at P${subscript(selected)})`, '');
      return;
    }
    const c = jointContinuity(spline, joint);
    writeCell(dom.joint, `${CONTINUITY_TEXT[c]} (segments ${joint.before + 1} | ${joint.after + 1})`, c);
  }

  const marks: { -readonly [K in keyof MathMarks]: MathMarks[K] } = {
    segment: null,
    window: null,
    point: null,
    comb: null,
    combTeeth: COMB_TEETH,
  };

  function showEmpty(): void {
    if (formVersion === -2) return;
    formVersion = -2;
    form = null;
    shownU = Number.NaN;
    writeCell(dom.segment, '— (no curve yet)', '');
    for (const c of [dom.u, dom.weights, dom.point]) writeCell(c, '—', '');
  }

  return {
    setOpen(next) {
      open = next;
      dom.region.hidden = !next;
      if (next) {
        formVersion = -1;
        jointVersion = -1;
        plotSized = false;
      }
    },
    frame(ctx, scale) {
      if (!open) return;
      const where = place();
      showJoint();
      if (!where) {
        showEmpty();
        return;
      }
      showForm(where.segment);
      showU(where.u);
      if (!form) return;
      const model = deps.model;
      const grain = deps.store.doc.settings.grain;
      marks.segment = model.samples.subarray(2 * where.segment * grain, 2 * ((where.segment + 1) * grain + 1));
      marks.window = form.window;
      marks.point = point;
      if (dom.comb.checked) {
        if (combVersion !== model.version || !comb) {
          combVersion = model.version;
          comb = curvatureComb(model.spline, COMB_TEETH, COMB_SCALE, comb);
        }
        marks.comb = comb;
      } else {
        marks.comb = null;
      }
      drawing.drawMathOverlay(ctx, marks, scale);
    },
    destroy() {
      listening.abort();
      plotObserver.disconnect();
      dom.region.remove();
    },
  };
}
