import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, withApp } from './harness';
import { openEditor } from './editorHelpers';

afterAll(closeBrowser);

describe('drawMarkers with a stride (the markers a drag defers, several to a sixteenth of a device pixel)', () => {
  it('reads only the multiples of the stride in its runs, and draws what drawing every marker draws', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      const result = await page.evaluate(() => {
        const h = window.__pathlab!;
        const W = 400,
          H = 200;
        // 40,000 markers along a wave from x = 20 to 820 world px, in three runs; drawn at 0.6 device px per
        // world px, those within a sixteenth of a device pixel of one another are a stride apart.
        const count = 40_000;
        const every = new Float64Array(2 * count);
        for (let k = 0; k < count; k++) {
          const x = 20 + k * 0.02;
          every[2 * k] = x;
          every[2 * k + 1] = 150 + 60 * Math.sin(x / 40);
        }
        // An upper bound on the distance between consecutive markers, as drawMarkers' spacing must be.
        let spacing = 0;
        for (let k = 1; k < count; k++)
          spacing = Math.max(
            spacing,
            Math.hypot(every[2 * k]! - every[2 * k - 2]!, every[2 * k + 1]! - every[2 * k - 1]!),
          );
        const stride = Math.ceil(1 / 16 / (0.6 * spacing));
        const runs = new Int32Array([0, 9_001, 12_003, 30_000, 31_000, 40_000]);
        const draw = (markers: Float64Array, stride: number) => {
          const canvas = new OffscreenCanvas(W, H);
          const ctx = canvas.getContext('2d')!;
          ctx.fillStyle = '#ffffff';
          ctx.fillRect(0, 0, W, H);
          ctx.setTransform(0.6, 0, 0, 0.6, 0, 0);
          h.drawMarkers(ctx, markers, 2.6, '#e0601f', 1, runs, null, spacing, stride);
          return ctx.getImageData(0, 0, W, H).data;
        };
        h.frameOptions.exactDrawing = true;
        const exact = draw(every, 1);
        h.frameOptions.exactDrawing = false;
        const all = draw(every, 1);
        // Only the multiples of the stride written; the others somewhere on the canvas they would show.
        const strided = every.slice();
        for (let k = 0; k < count; k++) {
          if (k % stride === 0) continue;
          strided[2 * k] = 600;
          strided[2 * k + 1] = 20;
        }
        const read = draw(strided, stride);
        const unread = draw(strided, 1);
        const apart = (a: Uint8ClampedArray, b: Uint8ClampedArray) => {
          let n = 0,
            most = 0;
          for (let i = 0; i < a.length; i += 4) {
            const d = Math.max(
              Math.abs(a[i]! - b[i]!),
              Math.abs(a[i + 1]! - b[i + 1]!),
              Math.abs(a[i + 2]! - b[i + 2]!),
            );
            if (d > 0) n++;
            most = Math.max(most, d);
          }
          return [n, most] as const;
        };
        const vsExact = [apart(all, exact), apart(read, exact)] as const;
        let inked = 0,
          stray = 0;
        for (let i = 0; i < all.length; i += 4) {
          if (all[i + 1]! < 250) inked++;
          if (unread[i + 1]! !== all[i + 1]!) stray++;
        }
        return { stride, inked, differ: apart(all, read)[0], stray, vsExact };
      });
      expect(result.stride).toBeGreaterThanOrEqual(3);
      // The wave is drawn: thousands of pixels.
      expect(result.inked).toBeGreaterThan(2500);
      // Read at the stride, the stale markers between are never drawn, and the picture is as close to every
      // marker drawn exactly (one by one, no screen budget) as reading every marker is: no pixel further from
      // it, and about as many pixels apart (which markers of those packed within a sixteenth of a pixel are
      // drawn differs, so some 200 edge pixels differ between the two by a few levels).
      const [[allApart, allMost], [readApart, readMost]] = result.vsExact;
      expect(readMost).toBeLessThanOrEqual(allMost);
      expect(readApart).toBeLessThanOrEqual(1.1 * allApart);
      expect(result.differ).toBeLessThan(0.1 * result.inked);
      // Read one by one, the same buffer draws the stale markers: they would show.
      expect(result.stray).toBeGreaterThan(100);
      expect(errors).toEqual([]);
    });
  }, 60_000);
});
