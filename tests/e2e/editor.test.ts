import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, openApp, screenshot } from './harness';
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
  pausePlayback,
  readoutNumber,
} from './editorHelpers';

afterAll(closeBrowser);

const FIVE = [
  { x: 120, y: 420 },
  { x: 260, y: 200 },
  { x: 420, y: 460 },
  { x: 580, y: 220 },
  { x: 740, y: 400 },
];

describe('drawing a path on the canvas', () => {
  it('an empty canvas shows the hint and no curve', async () => {
    const { page, context, errors } = await openApp();
    await page.getByLabel('Path editor').waitFor();
    await pausePlayback(page);
    await nextFrames(page);
    expect(await docPoints(page)).toEqual([]);
    await screenshot(page, 'editor-empty');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('clicking 5 points draws a curve through them and updates the readouts', async () => {
    const { page, context, errors } = await openApp();
    await page.getByLabel('Path editor').waitFor();
    await pausePlayback(page);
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
    for (let i = 1; i < FIVE.length; i++) chords += Math.hypot(FIVE[i]!.x - FIVE[i - 1]!.x, FIVE[i]!.y - FIVE[i - 1]!.y);
    const length = await readoutNumber(page, 'Path length');
    expect(length).toBeGreaterThan(chords * 0.999);
    expect(length).toBeLessThan(chords * 1.3);
    expect(await readoutNumber(page, 'Interpolation time')).toBeGreaterThanOrEqual(0);
    expect(await readoutNumber(page, 'Parameterisation time')).toBeGreaterThanOrEqual(0);
    await screenshot(page, 'editor-five-points');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('changing Tension, Curve, Grain or Density changes the drawing at once', async () => {
    const { page, context, errors } = await openApp();
    await page.getByLabel('Path editor').waitFor();
    await pausePlayback(page);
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
    await changed('Tension');
    const midAfter = await curvePoint(page, 1, 0.5);
    expect(Math.hypot(midAfter.x - midBefore.x, midAfter.y - midBefore.y)).toBeGreaterThan(3);
    expect(await colourNear(page, [midAfter], CURVE_RGB, 4)).toEqual([true]);
    await screenshot(page, 'editor-tension-1.5');

    await page.getByLabel('Curve', { exact: true }).selectOption('b-spline');
    await changed('Curve');
    // The B-spline approximates: it no longer passes through the middle point.
    const start = await curvePoint(page, 1, 0);
    expect(Math.hypot(start.x - FIVE[1]!.x, start.y - FIVE[1]!.y)).toBeGreaterThan(5);
    expect(await colourNear(page, [start], CURVE_RGB, 3)).toEqual([true]);
    await screenshot(page, 'editor-b-spline');

    await page.getByLabel('Grain', { exact: true }).fill('2');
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
    await changed('Density');
    expect(await countColour(page, MARKER_RGB, 30)).toBe(noMarkers);
    await page.getByLabel('Density', { exact: true }).fill('12');
    await changed('Density');
    expect(await countColour(page, MARKER_RGB, 30)).toBeGreaterThan(markersBefore);
    await screenshot(page, 'editor-density-12');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('arc-length on spaces the markers evenly along a segment; off, they bunch where the curve is slow', async () => {
    const { page, context, errors } = await openApp();
    await page.getByLabel('Path editor').waitFor();
    await pausePlayback(page);
    // A straight line with uneven segments and τ = 0 (no overshoot): chords are arc lengths, and equal steps
    // of u are not equal distances.
    await page.getByLabel('Tension', { exact: true }).fill('0');
    for (const p of [{ x: 100, y: 300 }, { x: 160, y: 300 }, { x: 700, y: 300 }, { x: 760, y: 300 }]) await clickCanvas(page, p);
    // Ratio of the largest to the smallest marker gap within the long middle segment (markers 4 … 7).
    const spread = (): Promise<number> =>
      page.evaluate(() => {
        const m = window.__pathlab!.model.markers;
        const gaps: number[] = [];
        for (let k = 5; k < 8; k++) gaps.push(Math.hypot(m[2 * k]! - m[2 * k - 2]!, m[2 * k + 1]! - m[2 * k - 1]!));
        return Math.max(...gaps) / Math.min(...gaps);
      });
    expect(await spread()).toBeLessThan(1.01);
    await page.getByLabel('Arc-length parameterisation', { exact: true }).uncheck();
    await nextFrames(page);
    expect(await spread()).toBeGreaterThan(1.8); // τ = 0: 3u² − 2u³ gives gaps 0.156, 0.344, 0.344
    await screenshot(page, 'editor-arc-length-off');
    expect(errors).toEqual([]);
    await context.close();
  });
});
