import { afterAll, describe, expect, it } from 'vitest';
import { readoutText } from './carHelpers';
import { closeBrowser, screenshot, withApp } from './harness';
import {
  CURVE_RGB,
  MARKER_RGB,
  canvasHash,
  countColour,
  POINT_STROKE_RGB,
  clickCanvas,
  colourNear,
  curvePoint,
  docPoints,
  nextFrames,
  FIVE,
  openEditor,
  readoutNumber,
  type XY,
} from './editorHelpers';

afterAll(closeBrowser);

describe('drawing a path on the canvas', () => {
  it('an empty canvas shows the hint and no curve', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      await nextFrames(page);
      expect(await docPoints(page)).toEqual([]);
      await screenshot(page, 'editor-empty');
      expect(errors).toEqual([]);
    });
  });

  it('clicking 5 points draws a curve through them and updates the readouts', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      for (const p of FIVE) await clickCanvas(page, p);
      await nextFrames(page);
      expect(await docPoints(page)).toEqual(FIVE);
      // Every point is drawn (its outline; the first may be under the paused sprite, which starts there) ...
      expect(await colourNear(page, FIVE.slice(1), POINT_STROKE_RGB, 6)).toEqual([true, true, true, true]);
      // ... and the curve passes along every segment.
      const along = [];
      for (let seg = 0; seg < 4; seg++) for (const u of [0.25, 0.5, 0.75]) along.push(await curvePoint(page, seg, u));
      expect(await colourNear(page, along, CURVE_RGB, 4)).toEqual(along.map(() => true));
      // The curve passes through the points (cardinal interpolates): its samples at the joints are the points.
      for (let seg = 0; seg < 4; seg++) {
        const p = await curvePoint(page, seg, 0);
        expect(Math.hypot(p.x - FIVE[seg]!.x, p.y - FIVE[seg]!.y)).toBeLessThan(1e-9);
      }
      // Readouts: 4 segments × grain 16 + 1 samples, a length longer than the polygon's chord sum.
      expect(await readoutNumber(page, 'Samples')).toBe(4 * 16 + 1);
      let chords = 0;
      for (let i = 1; i < FIVE.length; i++)
        chords += Math.hypot(FIVE[i]!.x - FIVE[i - 1]!.x, FIVE[i]!.y - FIVE[i - 1]!.y);
      const length = await readoutNumber(page, 'Path length');
      expect(length).toBeGreaterThan(chords * 0.999);
      expect(length).toBeLessThan(chords * 1.3);
      // The timings are measured durations, shown in ms with two decimals (never "—", NaN or negative).
      expect(await readoutText(page, 'Interpolation time')).toMatch(/^\d+\.\d{2} ms$/);
      expect(await readoutText(page, 'Parameterisation time')).toMatch(/^\d+\.\d{2} ms$/);
      await screenshot(page, 'editor-five-points');
      expect(errors).toEqual([]);
    });
  });

  it('changing Tension, Curve, Grain or Density changes the drawing at once', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      for (const p of FIVE) await clickCanvas(page, p);
      await page.keyboard.press('Escape'); // no selection ring in the pictures
      await nextFrames(page);
      let hash = await canvasHash(page);
      const changed = async (what: string): Promise<void> => {
        await nextFrames(page);
        const next = await canvasHash(page);
        expect(next, `${what} changes the drawing`).not.toBe(hash);
        hash = next;
      };

      const midBefore = await curvePoint(page, 1, 0.5);
      await page.getByLabel('Tension', { exact: true }).fill('1.5');
      await page.getByLabel('Tension', { exact: true }).press('Enter');
      await changed('Tension');
      const midAfter = await curvePoint(page, 1, 0.5);
      expect(Math.hypot(midAfter.x - midBefore.x, midAfter.y - midBefore.y)).toBeGreaterThan(3);
      expect(await colourNear(page, [midAfter], CURVE_RGB, 4)).toEqual([true]);
      await screenshot(page, 'editor-tension-1.5');

      await page.getByLabel('Curve', { exact: true }).selectOption('b-spline');
      await changed('Curve');
      // The B-spline approximates: it does not pass through the middle point.
      const start = await curvePoint(page, 1, 0);
      expect(Math.hypot(start.x - FIVE[1]!.x, start.y - FIVE[1]!.y)).toBeGreaterThan(5);
      expect(await colourNear(page, [start], CURVE_RGB, 3)).toEqual([true]);
      await screenshot(page, 'editor-b-spline');

      await page.getByLabel('Grain', { exact: true }).fill('2');
      await page.getByLabel('Grain', { exact: true }).press('Enter');
      await changed('Grain');
      expect(await readoutNumber(page, 'Samples')).toBe(4 * 2 + 1);

      // Marker-coloured pixels with the markers hidden: the sprite's, if any.
      const showMarkers = page.getByLabel('Show markers', { exact: true });
      await showMarkers.uncheck();
      await changed('Show markers');
      const noMarkers = await countColour(page, MARKER_RGB, 30);
      await showMarkers.check();
      await changed('Show markers');
      const markersBefore = await countColour(page, MARKER_RGB, 30);
      expect(markersBefore).toBeGreaterThan(noMarkers + 20);
      await page.getByLabel('Density', { exact: true }).fill('0');
      await page.getByLabel('Density', { exact: true }).press('Enter');
      await changed('Density');
      expect(await countColour(page, MARKER_RGB, 30)).toBe(noMarkers);
      await page.getByLabel('Density', { exact: true }).fill('12');
      await page.getByLabel('Density', { exact: true }).press('Enter');
      await changed('Density');
      expect(await countColour(page, MARKER_RGB, 30)).toBeGreaterThan(markersBefore);
      await screenshot(page, 'editor-density-12');
      expect(errors).toEqual([]);
    });
  });

  it('a fresh load selects Gauss–Legendre as the arc-length method', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      const method = page.getByLabel('Arc-length method', { exact: true });
      expect(await method.inputValue()).toBe('gauss');
      expect(await method.locator('option:checked').textContent()).toBe('Gauss–Legendre');
      expect(errors).toEqual([]);
    });
  });

  it('arc-length on spaces the markers evenly along the whole path, a short segment and a long one alike; off, equal steps of u bunch them on the short ones', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      // A straight line, τ = 0 (no overshoot): segments of 60, 540 and 60 px whose arc lengths are their chords.
      await page.getByLabel('Tension', { exact: true }).fill('0');
      await page.getByLabel('Tension', { exact: true }).press('Enter');
      const line = [
        { x: 100, y: 300 },
        { x: 160, y: 300 },
        { x: 700, y: 300 },
        { x: 760, y: 300 },
      ];
      for (const p of line) await clickCanvas(page, p);
      await page.keyboard.press('Escape');
      await nextFrames(page);
      // Each marker's arc distance, by the model: its (segment, u) by at(), checked against the marker's own
      // position, then distanceAt(segment, u).
      const distances = (): Promise<{ s: number[]; length: number; segments: number; x: number[] }> =>
        page.evaluate(() => {
          const { model } = window.__pathlab!;
          const m = model.markers;
          const s: number[] = [];
          const x: number[] = [];
          for (let k = 0; k < m.length / 2; k++) {
            x.push(m[2 * k]!);
            // On this line the arc distance of a marker is its x − 100; distanceAt must agree.
            const at = model.arc.at(m[2 * k]! - 100);
            if (Math.hypot(at.x - m[2 * k]!, at.y - m[2 * k + 1]!) > 1e-6)
              throw new Error(`marker ${k} is off the curve`);
            s.push(model.arc.distanceAt(at.segment, at.u));
          }
          return { s, length: model.arc.length, segments: model.spline.segmentCount, x };
        });
      const on = await distances();
      expect(on.segments).toBe(3);
      expect(on.length).toBeCloseTo(660, 6);
      // M = density 4 × 3 segments = 12 steps of 55 px, both ends of the open path included.
      expect(on.s.length).toBe(13);
      on.s.forEach((s, k) => {
        expect(s).toBeCloseTo(55 * k, 6);
      });
      // On the canvas: marker pixels at every 55 px, none halfway between.
      const at = (x: number): XY => ({ x, y: 300 });
      const view = await page.evaluate(() => window.__pathlab!.state.view);
      expect(view).toEqual({ scale: 1, offsetX: 0, offsetY: 0 });
      // (The first two and the last two sit under or beside control points, drawn over them.)
      const shown = on.x.slice(2, -2).map(at);
      expect(await colourNear(page, shown, MARKER_RGB, 2, 30)).toEqual(shown.map(() => true));
      const between = on.x.slice(2, -1).map((x) => at(x + 27.5));
      expect(await colourNear(page, between, MARKER_RGB, 2, 30)).toEqual(between.map(() => false));
      await screenshot(page, 'editor-markers-arc-on');

      await page.getByLabel('Arc-length parameterisation', { exact: true }).uncheck();
      await nextFrames(page);
      const off = await page.evaluate(() => {
        const { model } = window.__pathlab!;
        const m = model.markers;
        const rows: { x: number; y: number; px: number; py: number; s: number }[] = [];
        for (let seg = 0; seg < 3; seg++) {
          for (let j = 0; j < 4; j++) {
            const p = model.spline.point(seg, j / 4);
            const k = 4 * seg + j;
            rows.push({ x: m[2 * k]!, y: m[2 * k + 1]!, px: p.x, py: p.y, s: model.arc.distanceAt(seg, j / 4) });
          }
        }
        return { count: m.length / 2, rows };
      });
      // density per segment at u = j/4, no end marker.
      expect(off.count).toBe(12);
      for (const r of off.rows) {
        expect(r.x).toBeCloseTo(r.px, 9);
        expect(r.y).toBeCloseTo(r.py, 9);
      }
      // Arc steps between neighbours: short on the 60 px segments, long on the 540 px one (τ = 0: 3u² − 2u³).
      const step = (k: number): number => off.rows[k + 1]!.s - off.rows[k]!.s;
      expect(step(1)).toBeLessThan(25);
      expect(step(5)).toBeGreaterThan(150);
      expect(step(5) / step(4)).toBeGreaterThan(1.8);
      // On the canvas, all but the ones at u = 0, which sit under the control points.
      const offShown = off.rows.filter((_, k) => k % 4 !== 0).map((r) => at(r.x));
      expect(await colourNear(page, offShown, MARKER_RGB, 2, 30)).toEqual(offShown.map(() => true));
      // Where arc length put markers on the long segment and u-steps do not, no marker pixels now.
      const gone = on.x.filter((x) => x > 200 && x < 660 && off.rows.every((r) => Math.abs(r.x - x) > 12)).map(at);
      expect(gone.length).toBeGreaterThan(3);
      expect(await colourNear(page, gone, MARKER_RGB, 2, 30)).toEqual(gone.map(() => false));
      await screenshot(page, 'editor-markers-arc-off');
      expect(errors).toEqual([]);
    });
  });
});
