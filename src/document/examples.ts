// The example documents: small paths that each show one thing the lab is about. Plain data, world px;
// loading one fits it to the canvas, so the coordinates only need to be right relative to each other.
import type { Point } from '../spline/types';
import { EXAMPLE_LIST, type ExampleId, type ExampleInfo } from './exampleList';
import { DEFAULT_SETTINGS, type PathDocument, type Settings } from './types';

/** One example: how it is offered (exampleList.ts), what it shows and its document. */
export interface Example extends ExampleInfo {
  /** One or two sentences: what the example shows and what to change to see it. */
  readonly description: string;
  readonly doc: PathDocument;
}

const pts = (...xy: readonly (readonly [number, number])[]): readonly Point[] => xy.map(([x, y]) => ({ x, y }));

const doc = (points: readonly Point[], settings: Partial<Settings> = {}): PathDocument => ({
  points,
  settings: { ...DEFAULT_SETTINGS, ...settings },
});

/** n points round an ellipse (centre cx, cy; radii rx, ry), nudged by `wobble(k)` px outwards. */
function ring(n: number, cx: number, cy: number, rx: number, ry: number, wobble: (k: number) => number): Point[] {
  return Array.from({ length: n }, (_, k) => {
    const a = (2 * Math.PI * k) / n;
    const w = wobble(k);
    return { x: Math.round(cx + (rx + w) * Math.cos(a)), y: Math.round(cy + (ry + w) * Math.sin(a)) };
  });
}

/**
 * Twelve points on the lemniscate of Gerono, x = a·cos t, y = a·sin t·cos t, at t = π/12 + kπ/6, so none
 * falls on the crossing itself.
 */
function figureEight(cx: number, cy: number, a: number): Point[] {
  return Array.from({ length: 12 }, (_, k) => {
    const t = Math.PI / 12 + (k * Math.PI) / 6;
    return { x: Math.round(cx + a * Math.cos(t)), y: Math.round(cy + a * Math.sin(t) * Math.cos(t)) };
  });
}

/** What each example shows and what to change to see it, by id. */
const DESCRIPTIONS: { readonly [K in ExampleId]: string } = {
  tension:
    'One wave at τ = 0.5 (Catmull-Rom). Move the Tension slider to 0.2 and then 1.2: the same points give ' +
    'a tight, almost straight curve and then wide swings.',
  'coarse-grain':
    'Grain 8: each segment is drawn with only eight straight pieces, so the hairpin shows its corners. ' +
    'Raise Grain to smooth it; the car’s speed does not change, because arc length is exact.',
  'uneven-spacing':
    'Points close together, then far apart, with arc-length parameterisation off: the markers bunch on ' +
    'the short segments and the car rushes along the long ones. Tick Arc-length parameterisation to space ' +
    'them evenly.',
  'race-track':
    'A closed Cardinal loop with a chicane: the car laps it forever. Try Motion “Ease in–out” or the ' +
    'B-spline curve.',
  'figure-eight':
    'A closed curve that crosses itself: the walker keeps to the road and turns the shortest way at the crossing.',
  'bezier-s':
    'Every third point is an anchor the curve passes through; the two between are its handles, joined by ' +
    'the control polygon. Drag a handle to bend the S.',
};

/** Each example's document, by id. */
const DOCS: { readonly [K in ExampleId]: PathDocument } = {
  tension: doc(pts([80, 420], [200, 220], [340, 440], [480, 200], [620, 430], [760, 230], [880, 400]), {
    tension: 0.5,
  }),
  'coarse-grain': doc(pts([100, 520], [520, 500], [690, 430], [720, 320], [600, 260], [180, 250]), { grain: 8 }),
  'uneven-spacing': doc(pts([80, 420], [120, 400], [160, 392], [200, 388], [560, 250], [900, 400]), {
    arcLength: false,
    density: 8,
  }),
  'race-track': doc(
    ring(10, 480, 340, 330, 190, (k) => (k === 2 ? -90 : k === 7 ? 40 : 0)),
    { closed: true, speed: 320 },
  ),
  'figure-eight': doc(figureEight(480, 340, 360), { closed: true, sprite: 'walker', speed: 120 }),
  'bezier-s': doc(pts([120, 560], [120, 240], [420, 220], [480, 400], [540, 580], [840, 560], [840, 240]), {
    kind: 'bezier',
    density: 6,
  }),
};

export const EXAMPLES: readonly Example[] = EXAMPLE_LIST.map((info) => ({
  ...info,
  description: DESCRIPTIONS[info.id],
  doc: DOCS[info.id],
}));
