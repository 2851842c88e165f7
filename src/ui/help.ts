// Help: every gesture and shortcut, per input kind, in the sheet the "Help" button (and `?`) opens; and the
// short notes on the curves, both in the panel's "About the curves" and in the sheet. Both are data: a new
// gesture is a row in GESTURES, a new curve kind an entry in CURVE_NOTES. Loaded on first use (the sheet
// opened, or "About the curves" unfolded): header.ts and aboutCurves.ts import it dynamically.
import { el } from './controls';

/** A piece of help text: plain text, or a code span. */
type Run = string | { readonly code: string };

/** One note: the name it starts with, in bold, then the text. */
export interface HelpNote {
  readonly name: string;
  readonly text: readonly Run[];
}

/** What each curve kind does and what τ means, with the three.js and d3 equivalents. */
export const CURVE_NOTES: readonly HelpNote[] = [
  {
    name: 'Cardinal',
    text: [
      ' passes through every point. Tension τ scales the tangents: τ = 0 gives straight segments that stop at ' +
        'each point, τ = 0.5 is Catmull-Rom, larger τ swings wider. Our τ is three.js ',
      { code: 'CatmullRomCurve3' },
      '’s ',
      { code: 'tension' },
      '; d3-shape’s ',
      { code: 'curveCardinal.tension(t)' },
      ' is τ = (1 − t) / 2, so d3’s t = 0 is τ = 0.5.',
    ],
  },
  {
    name: 'Blended Parabolas',
    text: [
      ' also passes through every point, blending the parabolas through each three neighbours. On evenly ' +
        'spaced knots this is exactly Catmull-Rom (Cardinal with τ = 0.5).',
    ],
  },
  {
    name: 'B-spline (uniform cubic)',
    text: [
      ' approximates: it is pulled towards the points but does not pass through them, and it is the ' +
        'smoothest of the kinds, with the natural spline (its curvature is continuous).',
    ],
  },
  {
    name: 'Bézier',
    text: [
      ' uses every third point as an anchor the curve passes through; the two points between anchors are ' +
        'handles that set the direction and pull.',
    ],
  },
  {
    name: 'Catmull-Rom (α)',
    text: [
      ' passes through every point with knots spaced by distance to the power α, for unevenly clicked ' +
        'points: α = 0 is uniform (Cardinal τ = 0.5), α = 0.5 centripetal (no cusps or loops inside a ' +
        'segment), α = 1 chordal. d3-shape: ',
      { code: 'curveCatmullRom.alpha(α)' },
      '; three.js: ',
      { code: "CatmullRomCurve3(points, closed, 'centripetal')" },
      ' or ',
      { code: "'chordal'" },
      '.',
    ],
  },
  {
    name: 'Kochanek–Bartels',
    text: [
      ' (TCB) is the keyframe animator’s spline: through every point, with tension (tighter), continuity ' +
        '(corners) and bias (overshoot before or after) for the whole curve or per selected point; all 0 is ' +
        'Catmull-Rom. Neither d3-shape nor three.js has it; with T = C = B = 0 it equals d3’s ',
      { code: 'curveCardinal.tension(0)' },
      ' and three.js’s ',
      { code: "CatmullRomCurve3(points, closed, 'catmullrom', 0.5)" },
      '.',
    ],
  },
  {
    name: 'Natural cubic',
    text: [
      ' passes through every point with continuous curvature (C²), the draughtsman’s flexible spline; ' +
        'moving one point moves the whole curve a little, and open ends are straight (zero curvature), so ' +
        'Ends do not apply. d3-shape: ',
      { code: 'curveNatural' },
      '; three.js has no equivalent.',
    ],
  },
  {
    name: 'Ends',
    text: [
      ' decide how open Cardinal, Blended Parabola, B-spline, Catmull-Rom (α) and Kochanek–Bartels curves ' +
        'reach their first and last points: ' +
        'reflect a phantom point past the end, repeat the end point, or add nothing and stop one segment ' +
        'short of each end (none).',
    ],
  },
  {
    name: 'Arc-length parameterisation',
    text: [
      ' makes the car cover equal distances in equal times; without it the car moves evenly in the spline ' +
        'parameter and speeds up on long segments.',
    ],
  },
];

/** The input kinds the sheet has a section for, in its order. */
export const INPUT_KINDS = ['Mouse', 'Keyboard', 'Touch', 'Pen', 'Panel fields'] as const;
export type InputKind = (typeof INPUT_KINDS)[number];

/** One gesture or shortcut: what to do (keys or motion) and what it does. */
export interface Gesture {
  readonly input: string;
  readonly action: string;
}

/** Every gesture and shortcut, per input kind. Panning is a drag on empty canvas or with the middle button. */
export const GESTURES: Readonly<Record<InputKind, readonly Gesture[]>> = {
  Mouse: [
    { input: 'Click on empty canvas', action: 'Add a point at the end of the path' },
    { input: 'Drag a point', action: 'Move it' },
    { input: 'Double-click, or Alt+click, on the curve or polygon', action: 'Insert a point there' },
    { input: 'Drag on empty canvas, or drag with the middle button', action: 'Pan' },
    { input: 'Wheel', action: 'Zoom about the pointer' },
  ],
  Keyboard: [
    { input: 'Space (canvas focused)', action: 'Play or pause' },
    { input: 'Tab to the canvas', action: 'Show the keyboard cursor' },
    { input: 'Enter (canvas focused)', action: 'Add a point at the keyboard cursor' },
    { input: '[ and ] (canvas focused)', action: 'Select the previous or next point' },
    {
      input: 'Arrow keys',
      action: 'Nudge the selected point 1 px (with Shift: 10 px); with none selected, move the cursor 10 px (50 px)',
    },
    { input: 'Delete or Backspace', action: 'Remove the selected point' },
    { input: 'Escape', action: 'Deselect the point; close this sheet' },
    { input: 'Ctrl+Z (⌘Z on a Mac)', action: 'Undo' },
    { input: 'Ctrl+Shift+Z or Ctrl+Y (⇧⌘Z)', action: 'Redo' },
    { input: '?', action: 'Open this help' },
    { input: 'F', action: 'Lecture mode on or off (Escape leaves it)' },
    { input: 'Tab, Shift+Tab', action: 'Move between the canvas and the controls' },
  ],
  Touch: [
    { input: 'Tap on empty canvas', action: 'Add a point at the end of the path' },
    { input: 'Drag a point', action: 'Move it' },
    { input: 'Double-tap, or a long press, on the curve or polygon', action: 'Insert a point there' },
    { input: 'Drag on empty canvas', action: 'Pan' },
    { input: 'Pinch with two fingers', action: 'Zoom about the fingers; move them together to pan' },
  ],
  Pen: [
    { input: 'Tap on empty canvas', action: 'Add a point at the end of the path' },
    { input: 'Drag a point', action: 'Move it' },
    { input: 'Double-tap, or a long press, on the curve or polygon', action: 'Insert a point there' },
    { input: 'Drag on empty canvas', action: 'Pan' },
  ],
  'Panel fields': [
    { input: 'Type a number, then Enter or leave the field', action: 'Apply it (one undo step)' },
    { input: 'Escape in a field', action: 'Put the document’s value back' },
    { input: 'Drag a slider, or a run of arrow keys on it', action: 'Change the value live (one undo step)' },
    { input: 'Points table: type x or y, then Enter', action: 'Move that point exactly (one undo step)' },
  ],
};

function runs(text: readonly Run[]): (string | Node)[] {
  return text.map((r) => (typeof r === 'string' ? r : el('code', undefined, r.code)));
}

function notes(list: readonly HelpNote[]): HTMLParagraphElement[] {
  return list.map((n) => {
    const p = el('p');
    p.append(el('strong', undefined, n.name), ...runs(n.text));
    return p;
  });
}

/** The paragraphs of "About the curves" (the panel's section, aboutCurves.ts, adds them when first opened). */
export function curveNotes(): HTMLParagraphElement[] {
  return notes(CURVE_NOTES);
}

/** A section of the sheet: a heading and a two-column table of gestures. */
function gestureTable(kind: InputKind, rows: readonly Gesture[]): HTMLElement {
  const section = el('section', 'pl-help-kind');
  const heading = el('h3', undefined, kind);
  const table = el('table', 'pl-help-table');
  const head = el('tr');
  for (const text of ['Do', 'To']) {
    const th = el('th', undefined, text);
    th.scope = 'col';
    head.append(th);
  }
  table.append(el('thead'), el('tbody'));
  table.tHead?.append(head);
  for (const g of rows) {
    const tr = el('tr');
    const th = el('th', undefined, g.input);
    th.scope = 'row';
    tr.append(th, el('td', undefined, g.action));
    table.tBodies[0]?.append(tr);
  }
  section.append(heading, table);
  return section;
}

/**
 * The help sheet: a modal `<dialog>` named "Help" with a Close button, a table of gestures per input kind
 * and the curve notes. Escape closes it (the browser's own dialog behaviour) and focus returns to where it was.
 */
export function createHelpSheet(): HTMLDialogElement {
  const dialog = el('dialog', 'pl-help-sheet');
  const title = el('h2', undefined, 'Help');
  title.id = 'pl-help-title';
  dialog.setAttribute('aria-labelledby', title.id);
  const close = el('button', 'pl-button pl-help-close', 'Close');
  close.type = 'button';
  close.addEventListener('click', () => {
    dialog.close();
  });
  const top = el('div', 'pl-help-top');
  top.append(title, close);
  const curves = el('section', 'pl-help-kind');
  curves.append(el('h3', undefined, 'The curves'), ...notes(CURVE_NOTES));
  const body = el('div', 'pl-help-body');
  body.append(...INPUT_KINDS.map((k) => gestureTable(k, GESTURES[k])), curves);
  dialog.append(top, body);
  // A click on the backdrop (outside the sheet's box) closes it too.
  dialog.addEventListener('click', (e) => {
    if (e.target === dialog) {
      const r = dialog.getBoundingClientRect();
      const inside = e.clientX >= r.left && e.clientX <= r.right && e.clientY >= r.top && e.clientY <= r.bottom;
      if (!inside) dialog.close();
    }
  });
  return dialog;
}
