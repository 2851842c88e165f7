import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { movePoint } from '../../src/document/pointEdits';
import type { Point } from '../../src/spline';
import { createPathModel } from '../../src/path/pathModel';
import { MODEL_PARTS } from '../../src/path/modelParts';
import { markerRuns, markVisibleSegments, type HiddenBox, type WorldRect } from '../../src/path/visibleMarkers';
import { FULL_MATH as math } from '../helpers/fullMath';
import { serpentine } from '../helpers/serpentineDocument';

const meets = (a: WorldRect, l: number, t: number, r: number, b: number): boolean =>
  r >= a.left && l <= a.right && b >= a.top && t <= a.bottom;
const square = (p: Point, half: number): WorldRect => ({
  left: p.x - half,
  top: p.y - half,
  right: p.x + half,
  bottom: p.y + half,
});
const cover: WorldRect = { left: -10, top: -10, right: 500, bottom: 2000 };

/**
 * A points layer's test, as the static layer's: a box wholly inside `cover` is hidden, but not one that meets
 * any of `opens` (what presses uncovered), nor one within 16 px of the moving point or its three neighbours on
 * either side.
 */
function layerTest(opens: readonly WorldRect[], points: readonly Point[]): HiddenBox {
  return (l, t, r, b, moving) => {
    for (let d = -3; moving >= 0 && d <= 3; d++) {
      const p = points[moving + d];
      if (p && meets(square(p, 16), l, t, r, b)) return false;
    }
    for (const o of opens) if (meets(o, l, t, r, b)) return false;
    return l >= cover.left && r <= cover.right && t >= cover.top && b <= cover.bottom;
  };
}

const views: readonly WorldRect[] = [
  { left: -50, top: -50, right: 600, bottom: 600 },
  { left: 0, top: 200, right: 300, bottom: 1500 },
  { left: -1000, top: -1000, right: 2000, bottom: 5000 },
];

type Step =
  | { readonly k: 'view'; readonly v: number; readonly near: number }
  | { readonly k: 'prepare'; readonly blocks: number }
  | { readonly k: 'press'; readonly i: number; readonly patched: boolean }
  | { readonly k: 'move'; readonly dx: number; readonly dy: number }
  | { readonly k: 'release'; readonly patched: boolean; readonly completeFirst: boolean }
  | { readonly k: 'nudge'; readonly i: number; readonly dx: number }
  | { readonly k: 'redraw'; readonly none: boolean };

const step: fc.Arbitrary<Step> = fc.oneof(
  fc.record({ k: fc.constant('view' as const), v: fc.integer({ min: 0, max: 2 }), near: fc.constantFrom(0, 3) }),
  fc.record({ k: fc.constant('prepare' as const), blocks: fc.integer({ min: 0, max: 2 }) }),
  fc.record({
    k: fc.constant('press' as const),
    i: fc.constantFrom(700, 1200, 2500, 4000, 4500),
    patched: fc.boolean(),
  }),
  fc.record({
    k: fc.constant('move' as const),
    dx: fc.integer({ min: -30, max: 30 }),
    dy: fc.integer({ min: -30, max: 30 }),
  }),
  fc.record({ k: fc.constant('release' as const), patched: fc.boolean(), completeFirst: fc.boolean() }),
  fc.record({
    k: fc.constant('nudge' as const),
    i: fc.constantFrom(700, 2500, 4500),
    dx: fc.integer({ min: -20, max: 20 }),
  }),
  fc.record({ k: fc.constant('redraw' as const), none: fc.boolean() }),
);

describe('a press after flags worked out ahead, in any order of views, presses, moves, releases and redraws', () => {
  it('counts as current the markers a look at every segment counts', () => {
    const start = serpentine(5000);
    fc.assert(
      fc.property(fc.array(step, { maxLength: 16 }), (steps) => {
        const model = createPathModel(math, MODEL_PARTS);
        let doc = start;
        model.update(doc);
        let view = views[0]!;
        model.setViewport(view, 0);
        let opens: WorldRect[] = [];
        let hidden: HiddenBox | null = layerTest(opens, doc.points);
        model.setHidden(hidden);
        let pressed = -1;
        /** The model's runs, when deferred, equal those of every segment looked at with the test now. */
        const expectFullLook = (): void => {
          const runs = model.markerRuns;
          if (runs === null) return;
          const sp = model.spline;
          const flags = new Uint8Array(sp.segmentCount);
          markVisibleSegments(sp, view, flags, 0, sp.segmentCount - 1, hidden, pressed);
          const step = model.arc.length / (doc.settings.density * sp.segmentCount);
          const out = new Int32Array(sp.segmentCount + 3);
          const pairs = markerRuns(flags, model.arc, step, model.markers.length / 2, false, out);
          expect(Array.from(runs)).toEqual(Array.from(out.subarray(0, 2 * pairs)));
        };
        for (const s of steps) {
          if (s.k === 'view') {
            view = { ...views[s.v]! };
            model.setViewport(view, s.near);
          } else if (s.k === 'prepare') {
            let blocks = s.blocks;
            model.prepareDeferral(() => blocks-- > 0);
          } else if (s.k === 'press' && pressed < 0) {
            // What the press uncovers, and a rectangle that holds it and the live points' squares, as a patch's.
            const points = doc.points;
            const open = square(points[s.i]!, 40);
            let { left, top, right, bottom } = open;
            for (let d = -3; d <= 3; d++) {
              const q = points[s.i + d];
              if (!q) continue;
              left = Math.min(left, q.x - 16);
              top = Math.min(top, q.y - 16);
              right = Math.max(right, q.x + 16);
              bottom = Math.max(bottom, q.y + 16);
            }
            opens = s.patched ? [...opens, open] : [open];
            hidden = layerTest(opens, points);
            model.setHidden(
              hidden,
              s.patched ? { left: left - 1, top: top - 1, right: right + 1, bottom: bottom + 1 } : null,
            );
            if (model.deferFor(s.i)) pressed = s.i;
          } else if (s.k === 'move' && pressed >= 0) {
            const p = doc.points[pressed]!;
            const edit = movePoint(doc, pressed, { x: p.x + s.dx, y: p.y + s.dy });
            model.update(edit.doc, edit.change, true);
            doc = edit.doc;
          } else if (s.k === 'release' && pressed >= 0) {
            if (s.completeFirst) model.completeMarkers();
            if (!s.patched) opens = [];
            hidden = layerTest(opens, doc.points);
            model.setHidden(hidden);
            expectFullLook();
            model.completeMarkers();
            pressed = -1;
          } else if (s.k === 'nudge' && pressed < 0) {
            const p = doc.points[s.i]!;
            const edit = movePoint(doc, s.i, { x: p.x + s.dx, y: p.y });
            model.update(edit.doc, edit.change);
            doc = edit.doc;
          } else if (s.k === 'redraw' && pressed < 0) {
            opens = [];
            hidden = s.none ? null : layerTest(opens, doc.points);
            model.setHidden(hidden);
          }
          expectFullLook();
        }
      }),
      {
        numRuns: 200,
        // A patched press after the flags were worked out with nothing hidden: its rectangle says nothing then.
        examples: [
          [
            [
              { k: 'redraw', none: true },
              { k: 'prepare', blocks: 2 },
              { k: 'press', i: 700, patched: true },
            ],
          ],
        ],
      },
    );
  }, 120_000);
});
