import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, openApp, screenshot } from './harness';
import {
  CURVE_RGB,
  POINT_STROKE_RGB,
  clickCanvas,
  colourNear,
  curvePoint,
  docPoints,
  nextFrames,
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
    await nextFrames(page);
    expect(await docPoints(page)).toEqual([]);
    await screenshot(page, 'editor-empty');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('clicking 5 points draws a curve through them and updates the readouts', async () => {
    const { page, context, errors } = await openApp();
    await page.getByLabel('Path editor').waitFor();
    for (const p of FIVE) await clickCanvas(page, p);
    await nextFrames(page);
    expect(await docPoints(page)).toEqual(FIVE);
    // Every point is drawn (its outline) ...
    expect(await colourNear(page, FIVE, POINT_STROKE_RGB, 6)).toEqual(FIVE.map(() => true));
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
});
