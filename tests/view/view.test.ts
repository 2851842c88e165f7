import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { segmentBox } from '../../src/path/segmentBox';
import { createSpline } from '../../src/spline/createSpline';
import { sampleSpline } from '../../src/spline/sampleSpline';
import {
  allVisible,
  FIT_MARGIN,
  fitView,
  IDENTITY_VIEW,
  MAX_SCALE,
  MIN_SCALE,
  panBy,
  screen,
  toScreen,
  toWorld,
  world,
  zoomAbout,
} from '../../src/view';
import { expectClose, expectPointClose } from '../helpers/close';

/** The exact boxes of a curve's segments, from its coefficients. */
const boxesOf = (c: Float64Array) => ({
  count: c.length / 8,
  box: (i: number, out: Float64Array) => {
    segmentBox(c, i, out);
  },
});

describe('the view transform', () => {
  it('fitting no points gives the identity', () => {
    expect(fitView([], 800, 600)).toEqual(IDENTITY_VIEW);
  });

  it('fitting one point centres it', () => {
    const v = fitView([world(500, -300)], 800, 600);
    expectPointClose(toScreen(v, world(500, -300)), screen(400, 300));
  });

  it('the identity maps world px to screen px', () => {
    expectPointClose(toScreen(IDENTITY_VIEW, world(12, 34)), screen(12, 34));
  });

  it('toWorld inverts toScreen (property)', () => {
    const c = fc.double({ min: -1e4, max: 1e4, noNaN: true });
    fc.assert(
      fc.property(c, c, fc.double({ min: MIN_SCALE, max: MAX_SCALE, noNaN: true }), c, c, (x, y, scale, ox, oy) => {
        const v = { scale, offsetX: ox, offsetY: oy };
        expectPointClose(toWorld(v, toScreen(v, world(x, y))), world(x, y), 1e-9);
      }),
      { seed: 17, numRuns: 300 },
    );
  });

  it('zooming keeps the world point under the anchor fixed and clamps the scale', () => {
    const v = panBy(IDENTITY_VIEW, 30, -20);
    const anchor = screen(200, 150);
    const before = toWorld(v, anchor);
    const z = zoomAbout(v, anchor, 2.5);
    expectClose(z.scale, 2.5);
    expectPointClose(toWorld(z, anchor), before, 1e-12);
    expect(zoomAbout(v, anchor, 1e9).scale).toBe(MAX_SCALE);
    expect(zoomAbout(v, anchor, 1e-9).scale).toBe(MIN_SCALE);
  });

  it('fit leaves at least 5 % of the canvas clear on every side, around the curve as well as the points', () => {
    expect(FIT_MARGIN).toBeGreaterThanOrEqual(0.05);
    const pts = [world(0, 0), world(100, 0), world(200, 0)];
    // A curve that swings 40 px above and below its points.
    const samples = new Float64Array([0, 0, 50, -40, 100, 0, 150, 40, 200, 0]);
    for (const [w, h] of [
      [1400, 900],
      [390, 420],
      [3000, 400],
    ] as const) {
      const v = fitView(pts, w, h, 0, samples);
      for (let i = 0; i < samples.length; i += 2) {
        const p = toScreen(v, world(samples[i]!, samples[i + 1]!));
        expect(Math.min(p.x, w - p.x) / w).toBeGreaterThanOrEqual(0.05 - 1e-12);
        expect(Math.min(p.y, h - p.y) / h).toBeGreaterThanOrEqual(0.05 - 1e-12);
      }
    }
    // Without the samples the swing is not framed: it would cross the top edge of a short canvas.
    const pointsOnly = fitView(pts, 3000, 300, 0);
    expect(toScreen(pointsOnly, world(50, -40)).y).toBeLessThan(0.05 * 300);
  });

  it("fit with the segments' exact boxes gives the same view as reading every sample", () => {
    const kinds = ['cardinal', 'b-spline', 'bezier', 'blended-parabola', 'natural', 'catmull-rom'] as const;
    fc.assert(
      fc.property(
        fc.array(fc.tuple(fc.integer({ min: -500, max: 500 }), fc.integer({ min: -500, max: 500 })), {
          minLength: 4,
          maxLength: 40,
        }),
        fc.constantFrom(...kinds),
        fc.constantFrom(1, 3, 16),
        fc.double({ min: -1, max: 2, noNaN: true }),
        (xy, kind, grain, tension) => {
          const pts = xy.map(([x, y]) => world(x, y));
          const spline = createSpline(pts, { kind, tension });
          const c = spline.coefficients;
          if (c.length === 0) return;
          const samples = sampleSpline(spline, grain);
          const boxes = boxesOf(c);
          expect(fitView(pts, 800, 600, 40, samples, boxes)).toEqual(fitView(pts, 800, 600, 40, samples));
        },
      ),
      { numRuns: 300 },
    );
    // A segment whose box leaves the points' box has its samples read: the swing is framed.
    const pts = [world(0, 0), world(100, 0), world(200, 0), world(300, 0)];
    const spline = createSpline(pts, { kind: 'bezier' });
    const lifted = [world(0, 0), world(100, -1000), world(200, 1000), world(300, 0)];
    const swing = createSpline(lifted, { kind: 'bezier' });
    const c = swing.coefficients;
    const boxes = boxesOf(c);
    const v = fitView(pts, 800, 600, 40, sampleSpline(swing, 16), boxes);
    expect(v).toEqual(fitView(pts, 800, 600, 40, sampleSpline(swing, 16)));
    expect(v.scale).toBeLessThan(fitView(pts, 800, 600, 40, sampleSpline(spline, 16), boxes).scale);
  });

  it('fit frames every point inside the canvas with its margin', () => {
    const pts = [world(-1000, 20), world(3000, 900), world(150, -700)];
    const v = fitView(pts, 640, 480, 40);
    expect(allVisible(v, pts, 640, 480, 39.999)).toBe(true);
    expect(allVisible(IDENTITY_VIEW, pts, 640, 480)).toBe(false);
  });
});
