import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, withApp } from './harness';
import { openEditor } from './editorHelpers';

afterAll(closeBrowser);

/**
 * Markers and control points drawn in software in two parts (drawPath's `range`, the static layer's frames of a
 * large document) give the pixels of one call, also where the second part lands on the first's (a path that
 * goes round its loop again); a part left open composites nothing, and a call on another canvas between the
 * parts leaves neither canvas anything of it.
 */
describe('markers and points drawn in two parts', () => {
  it('give the pixels of one call, and a drawing left open is dropped by a call between', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      const result = await page.evaluate(async () => {
        const h = window.__pathlab!;
        const W = 400,
          H = 300;
        /** Along a loop gone round twice, with a drift so that the second round lies over the first's edges. */
        const along = (count: number) => {
          const xy = new Float64Array(2 * count);
          for (let k = 0; k < count; k++) {
            const t = (4 * Math.PI * k) / count;
            xy[2 * k] = 200 + 150 * Math.cos(t) + (k < count / 2 ? 0 : 1.3);
            xy[2 * k + 1] = 150 + 110 * Math.sin(2 * t) + (k < count / 2 ? 0 : 0.7);
          }
          return xy;
        };
        const canvas = () => {
          const ctx = new OffscreenCanvas(W, H).getContext('2d')!;
          ctx.fillStyle = '#ffffff';
          ctx.fillRect(0, 0, W, H);
          return ctx;
        };
        const pixels = (ctx: OffscreenCanvasRenderingContext2D) => ctx.getImageData(0, 0, W, H).data;
        const differing = (a: Uint8ClampedArray, b: Uint8ClampedArray) => {
          let n = 0;
          for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) n++;
          return n;
        };
        const blank = pixels(canvas());

        // 20,000 markers, 0.09 world px apart at most, drawn at 1.5 device px per world px.
        const markers = along(20_000);
        let spacing = 0;
        for (let k = 1; k < markers.length / 2; k++)
          spacing = Math.max(
            spacing,
            Math.hypot(markers[2 * k]! - markers[2 * k - 2]!, markers[2 * k + 1]! - markers[2 * k - 1]!),
          );
        const mark = (ctx: OffscreenCanvasRenderingContext2D, range?: readonly [number, number], dx = 0) => {
          ctx.setTransform(1.5, 0, 0, 1.5, -100 + dx, -75);
          h.drawMarkers(ctx, markers, 2.6, '#e0601f', 1, undefined, null, spacing, 1, range);
          ctx.setTransform(1, 0, 0, 1, 0, 0);
        };
        const oneMarkers = canvas();
        mark(oneMarkers);
        // The call between draws them elsewhere: what the open part wrote would show beside them.
        const elsewhere = canvas();
        mark(elsewhere, undefined, 30);
        const half = 10_000;
        const inParts = canvas();
        mark(inParts, [0, half]);
        const openMarkers = differing(pixels(inParts), blank);
        mark(inParts, [half, Infinity]);
        const left = canvas();
        mark(left, [0, half]);
        const between = canvas();
        mark(between, undefined, 30);
        mark(left, [half, Infinity]);

        // 12,000 control points along the same loop, stamped at devicePixelRatio 1 with the world scaled 1.5.
        const xy = along(12_000);
        const points = Array.from({ length: 12_000 }, (_, i) => ({ x: xy[2 * i]!, y: xy[2 * i + 1]! }));
        const stamp = async (ctx: OffscreenCanvasRenderingContext2D, range?: readonly [number, number]) => {
          ctx.setTransform(1.5, 0, 0, 1.5, -100, -75);
          await h.stampPoints(ctx, points, 1, range);
          ctx.setTransform(1, 0, 0, 1, 0, 0);
        };
        const onePoints = canvas();
        await stamp(onePoints);
        const pointsInParts = canvas();
        // Stamped last to first: the part with the last points comes first.
        await stamp(pointsInParts, [6_000, Infinity]);
        const openPoints = differing(pixels(pointsInParts), blank);
        await stamp(pointsInParts, [0, 6_000]);
        const pointsLeft = canvas();
        await stamp(pointsLeft, [6_000, Infinity]);
        const pointsBetween = canvas();
        await stamp(pointsBetween);
        await stamp(pointsLeft, [0, 6_000]);
        return {
          markersDrawn: differing(pixels(oneMarkers), blank),
          openMarkers,
          markersParts: differing(pixels(inParts), pixels(oneMarkers)),
          markersBetween: differing(pixels(between), pixels(elsewhere)),
          markersLeft: differing(pixels(left), pixels(oneMarkers)),
          pointsDrawn: differing(pixels(onePoints), blank),
          openPoints,
          pointsParts: differing(pixels(pointsInParts), pixels(onePoints)),
          pointsBetween: differing(pixels(pointsBetween), pixels(onePoints)),
          pointsLeft: differing(pixels(pointsLeft), pixels(onePoints)),
        };
      });
      expect(result.markersDrawn).toBeGreaterThan(10_000);
      expect(result.pointsDrawn).toBeGreaterThan(10_000);
      expect(result).toEqual({
        markersDrawn: result.markersDrawn,
        openMarkers: 0,
        markersParts: 0,
        markersBetween: 0,
        markersLeft: 0,
        pointsDrawn: result.pointsDrawn,
        openPoints: 0,
        pointsParts: 0,
        pointsBetween: 0,
        pointsLeft: 0,
      });
      expect(errors).toEqual([]);
    });
  });
});
