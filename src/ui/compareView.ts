// What the "Compare" fieldset does, loaded on its first use: the ghost and sweep curves drawn under the
// path (recomputed when the path or a setting changes, never per frame), the uniform-u car stepped beside
// the exact one with its motion on the plots, and the arc-length methods table.
import './compare.css';
import type { Settings } from '../document';
import {
  distanceFraction,
  followAnimation,
  motionSeries,
  startFollowing,
  stepAnimation,
  type AnimationState,
  type MotionSettings,
  type StepInput,
} from '../motion';
import { splineOptions } from '../path';
import type { Ctx2D } from '../render/context';
import { drawCompareCurves, type CompareCurve } from '../render/drawCompareCurves';
import { drawTranslucentSprite } from '../render/drawTranslucentSprite';
import {
  COMPARED_METHODS,
  REFERENCE_TOLERANCE,
  THREE_DEFAULT_DIVISIONS,
  compareArcMethods,
  type ComparedMethod,
  type MethodRow,
} from '../spline/compareArcMethods';
import { TENSION_SWEEP, ghostKinds, sampleCurve } from '../spline/compareCurves';
import { SPLINE_KINDS, type SplineKind } from '../spline/types';
import type { CompareControls, CompareHost, CompareTools } from './compareSection';
import { el } from './controls';
import { SPLINE_KIND_LABELS } from './optionLabels';

/**
 * Each kind's ghost colour, by its place in SPLINE_KINDS (a kind added to the list takes the next one):
 * distinct hues, each at least 4.2:1 against the white canvas, none the path's teal.
 */
const GHOST_COLOURS = ['#d9480f', '#7048e8', '#1c7ed6', '#c2255c', '#2b8a3e', '#9c36b5', '#5c940d', '#a61e4d'];
/** The sweep's colours, graded from orange (τ = 0) to indigo (τ = 1.2), each at least 3.5:1 on white. */
const SWEEP_COLOURS = ['#e8590c', '#d6336c', '#9c36b5', '#364fc7'];
const GHOST_STYLE = { width: 1.75, dash: [7, 4], alpha: 'cc' };
const SWEEP_STYLE = { width: 1.75, dash: [] as number[] };
/** The uniform-u car's opacity. */
const CAR_ALPHA = 0.5;

const METHOD_LABELS: Readonly<Record<ComparedMethod, string>> = {
  gauss: 'Gauss–Legendre',
  simpson: 'Simpson',
  'drawn-chords': 'Chords over the drawn samples',
  'three-chords': `${THREE_DEFAULT_DIVISIONS} chords (three.js default)`,
};

function ghostColour(kind: SplineKind): string {
  return GHOST_COLOURS[SPLINE_KINDS.indexOf(kind) % GHOST_COLOURS.length]!;
}

function legendItem(colour: string, text: string, dashed: boolean): HTMLLIElement {
  const item = el('li');
  const swatch = el('span', dashed ? 'pl-compare-swatch is-dashed' : 'pl-compare-swatch');
  swatch.style.setProperty('--swatch', colour);
  swatch.setAttribute('aria-hidden', 'true');
  item.append(swatch, el('span', undefined, text));
  return item;
}

function setText(node: HTMLElement, text: string): void {
  if (node.textContent !== text) node.textContent = text;
}

/** The relative error as "3.4e-5", or "0" when exact to rounding. */
function formatError(e: number): string {
  return e === 0 ? '0' : e.toExponential(1);
}

/** Wires the section's controls; `measureNow`: the methods button was pressed before this loaded. */
export function setupCompareView(
  controls: CompareControls,
  host: CompareHost,
  animation: AnimationState,
  measureNow: boolean,
): CompareTools {
  const { store, model, plots } = host;

  // --- ghost and sweep curves, computed for a path version and settings, drawn into the static layer
  const curves: CompareCurve[] = [];
  const buffers: Float64Array[] = [];
  let computedFor: { version: number; settings: Settings | null; ghosts: boolean; sweep: boolean } = {
    version: -1,
    settings: null,
    ghosts: false,
    sweep: false,
  };
  const buffer = (k: number): Float64Array | undefined => buffers[k];
  const recompute = (): void => {
    const doc = store.doc;
    const s = doc.settings;
    const ghosts = controls.ghosts.checked;
    const sweep = controls.sweep.checked;
    const c = computedFor;
    if (c.version === model.version && c.settings === s && c.ghosts === ghosts && c.sweep === sweep) return;
    computedFor = { version: model.version, settings: s, ghosts, sweep };
    curves.length = 0;
    const base = splineOptions(s);
    let k = 0;
    const add = (samples: Float64Array, colour: string, width: number, dash: readonly number[]): void => {
      buffers[k] = samples.buffer === buffers[k]?.buffer ? buffers[k]! : samples;
      curves.push({ samples, colour, width, dash });
      k++;
    };
    // The sweep first, so the ghosts' dashes show over it.
    if (sweep) {
      TENSION_SWEEP.forEach((tension, i) => {
        const samples = sampleCurve(doc.points, { ...base, kind: 'cardinal', tension }, s.grain, buffer(k));
        add(samples, SWEEP_COLOURS[i]!, SWEEP_STYLE.width, SWEEP_STYLE.dash);
      });
    }
    if (ghosts) {
      for (const kind of ghostKinds(s.kind)) {
        const samples = sampleCurve(doc.points, { ...base, kind }, s.grain, buffer(k));
        add(samples, `${ghostColour(kind)}${GHOST_STYLE.alpha}`, GHOST_STYLE.width, GHOST_STYLE.dash);
      }
    }
  };
  const underlay = (ctx: Ctx2D, scale: number): void => {
    recompute();
    drawCompareCurves(ctx, curves, scale);
  };

  /** The kind the ghost legend was written for: it changes only with the kind, not with every edit. */
  let legendKind: SplineKind | null = null;
  const writeGhostLegend = (): void => {
    const kind = store.doc.settings.kind;
    if (kind === legendKind) return;
    legendKind = kind;
    const items = ghostKinds(kind).map((k) => legendItem(ghostColour(k), SPLINE_KIND_LABELS[k], true));
    const note = el(
      'li',
      'pl-compare-note',
      'Blended Parabolas lies exactly on Cardinal τ = 0.5 (both are Catmull-Rom on evenly spaced knots): at τ = 0.5 one hides the other.',
    );
    controls.ghostLegend.replaceChildren(...items, note);
    controls.ghostLegend.setAttribute('aria-label', `Ghost curves: the other kinds on the same points`);
  };
  const writeSweepLegend = (): void => {
    const items = TENSION_SWEEP.map((tension, i) =>
      legendItem(SWEEP_COLOURS[i]!, `Cardinal τ = ${tension}${tension === 0.5 ? ' (Catmull-Rom)' : ''}`, false),
    );
    controls.sweepLegend.replaceChildren(...items);
    controls.sweepLegend.setAttribute('aria-label', 'Tension sweep: Cardinal at four tensions');
  };
  writeSweepLegend();

  const curvesChanged = (): void => {
    controls.ghostLegend.hidden = !controls.ghosts.checked;
    controls.sweepLegend.hidden = !controls.sweep.checked;
    if (controls.ghosts.checked) writeGhostLegend();
    tools.underlay = controls.ghosts.checked || controls.sweep.checked ? underlay : null;
    host.invalidate();
  };

  // --- the uniform-u car: a second animation state, keeping time with the exact car, arc length off
  const carSettings: { -readonly [K in keyof MotionSettings]: MotionSettings[K] } = {
    speed: 200,
    profile: { kind: 'uniform' },
    loop: 'loop',
    arcLength: false,
  };
  const carInput: { -readonly [K in keyof StepInput]: StepInput[K] } = {
    now: 0,
    settings: carSettings,
    path: model,
    reducedMotion: false,
  };
  let seriesVersion = -1;
  const PLOT_LABEL = 'Violet: the uniform-u car (equal steps of u).';
  const carChanged = (): void => {
    if (controls.uniformCar.checked) {
      startFollowing(animation);
      seriesVersion = -1;
    } else {
      plots.setSecond(null);
    }
    host.requestRender();
  };

  // --- the arc-length methods table
  const table = el('table', 'pl-compare-table');
  const caption = el('caption', undefined, 'Arc-length methods');
  const head = el('thead');
  const headRow = el('tr');
  for (const title of ['Method', 'Length (px)', 'Relative error', 'Time (ms)', 'Speed evaluations']) {
    const th = el('th', undefined, title);
    th.scope = 'col';
    headRow.append(th);
  }
  head.append(headRow);
  const body = el('tbody');
  const cells = new Map<ComparedMethod, { label: HTMLTableCellElement; tds: HTMLTableCellElement[] }>();
  for (const method of COMPARED_METHODS) {
    const tr = el('tr');
    const label = el('th', undefined, METHOD_LABELS[method]);
    label.scope = 'row';
    const tds = [el('td'), el('td'), el('td'), el('td')];
    tr.append(label, ...tds);
    body.append(tr);
    cells.set(method, { label, tds });
  }
  table.append(caption, head, body);
  const reference = el('p', 'pl-hint');
  const stale = el('p', 'pl-hint');
  stale.setAttribute('role', 'status');
  let measuredVersion = -1;

  const measure = (): void => {
    const s = store.doc.settings;
    let result;
    try {
      result = compareArcMethods(model.spline, { grain: s.grain });
    } catch (error) {
      stale.textContent = error instanceof Error ? error.message : String(error);
      return;
    }
    const rows = new Map<ComparedMethod, MethodRow>(result.rows.map((r) => [r.method, r]));
    for (const [method, { label, tds }] of cells) {
      const r = rows.get(method);
      if (!r) continue;
      if (method === 'drawn-chords') setText(label, `${METHOD_LABELS[method]} (grain ${s.grain})`);
      setText(tds[0]!, r.length.toFixed(3));
      setText(tds[1]!, formatError(r.relativeError));
      setText(tds[2]!, r.ms.toFixed(3));
      setText(
        tds[3]!,
        r.pointEvaluations > 0
          ? `0 (${r.pointEvaluations.toLocaleString('en-US')} points)`
          : r.speedEvaluations.toLocaleString('en-US'),
      );
    }
    reference.textContent =
      `Reference: Gauss–Legendre at tolerance ${REFERENCE_TOLERANCE.toExponential(0)}, whose error bound is proven: ` +
      `${result.reference.toFixed(6)} px. Gauss–Legendre and Simpson run at 1e-10; chords are always short of ` +
      `the curve, and the ${THREE_DEFAULT_DIVISIONS} chords span the whole path whatever the grain.`;
    measuredVersion = model.version;
    stale.textContent = '';
    if (!table.isConnected) controls.methodsOutput.append(table, reference, stale);
  };
  controls.methods.addEventListener('click', measure);

  // The section lives as long as the page: no unsubscribe.
  store.subscribe(() => {
    if (controls.ghosts.checked) writeGhostLegend();
    if (measuredVersion >= 0 && model.version !== measuredVersion) {
      setText(stale, 'The path has changed since: press “Compare arc-length methods” again.');
    }
  });

  const tools: { -readonly [K in keyof CompareTools]: CompareTools[K] } = {
    underlay: null,
    step(leader, input) {
      if (!controls.uniformCar.checked) return;
      const s = input.settings;
      carSettings.speed = s.speed;
      carSettings.profile = s.profile;
      carSettings.loop = s.loop;
      carInput.now = input.now;
      carInput.path = input.path;
      carInput.reducedMotion = input.reducedMotion;
      followAnimation(leader, animation);
      stepAnimation(animation, carInput);
      if (animation.motionVersion !== seriesVersion) {
        seriesVersion = animation.motionVersion;
        const profile = s.profile;
        const series = motionSeries({
          arc: input.path.arc,
          spline: input.path.spline,
          arcLength: false,
          speed: s.speed,
          fraction: (u) => distanceFraction(profile, u),
        });
        plots.setSecond(series, PLOT_LABEL);
      }
    },
    drawCar(ctx, sprite, scale, anchor) {
      if (controls.uniformCar.checked && animation.visible) {
        drawTranslucentSprite(ctx, sprite, animation.pose, scale, CAR_ALPHA, anchor);
      }
    },
  };

  controls.ghosts.addEventListener('change', curvesChanged);
  controls.sweep.addEventListener('change', curvesChanged);
  controls.uniformCar.addEventListener('change', carChanged);
  // The state the controls were in when this loaded (the change that loaded it included).
  curvesChanged();
  if (controls.uniformCar.checked) carChanged();
  if (measureNow) measure();
  return tools;
}
