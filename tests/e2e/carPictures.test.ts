import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, screenshot, SCREENSHOT_DIR, withApp } from './harness';
import { loadPath, openAppWithClock, readoutText, run, setPlaying, sprite, spriteOnScreen } from './carHelpers';

afterAll(closeBrowser);

/** Right along the top, straight down, left along the bottom. */
const HOOK = [
  { x: 120, y: 150 },
  { x: 420, y: 150 },
  { x: 700, y: 150 },
  { x: 700, y: 300 },
  { x: 700, y: 450 },
  { x: 420, y: 450 },
  { x: 120, y: 450 },
];

/** Runs the clock in small steps until the sprite satisfies `reached` (or fails after `limitMs`). */
async function driveUntil(
  page: Page,
  reached: (s: Awaited<ReturnType<typeof sprite>>) => boolean,
  limitMs = 20_000,
): Promise<void> {
  for (let t = 0; t < limitMs; t += 20) {
    if (reached(await sprite(page))) return;
    await run(page, 20);
  }
  throw new Error('the sprite never got there');
}

/** Saves a close-up (200 × 140 CSS px around the sprite) next to the full screenshots. */
async function closeUp(page: Page, name: string): Promise<void> {
  const box = (await page.getByLabel('Path editor').boundingBox())!;
  const at = await spriteOnScreen(page);
  mkdirSync(SCREENSHOT_DIR, { recursive: true });
  await page.screenshot({
    path: join(SCREENSHOT_DIR, `${name}-closeup.png`),
    clip: { x: box.x + at.x - 100, y: box.y + at.y - 70, width: 200, height: 140 },
  });
}

/**
 * Counts pixels of the tyres' near-black within 40 CSS px of the sprite, above and below its centre on
 * screen (with the car upright, the wheels are below), and finds the mean offset of the headlight's pale
 * yellow from the centre, CSS px (the nose: ahead along the heading).
 */
async function carPixels(page: Page): Promise<{ above: number; below: number; lightX: number; lights: number }> {
  const at = await spriteOnScreen(page);
  return page.evaluate((at) => {
    const canvas = document.querySelector<HTMLCanvasElement>('#editor')!;
    const k = canvas.width / canvas.getBoundingClientRect().width;
    const ctx = canvas.getContext('2d')!;
    const r = 40 * k;
    const x0 = Math.round(at.x * k - r);
    const y0 = Math.round(at.y * k - r);
    const n = Math.round(2 * r);
    const data = ctx.getImageData(x0, y0, n, n).data;
    let above = 0;
    let below = 0;
    let lights = 0;
    let lightX = 0;
    for (let j = 0; j < n; j++) {
      for (let i = 0; i < n; i++) {
        const o = 4 * (j * n + i);
        // b < 200: an orange marker's anti-aliased edge on white (b > 205 wherever g > 220) is not a headlight.
        if (data[o]! > 235 && data[o + 1]! > 220 && data[o + 2]! > 140 && data[o + 2]! < 200) {
          lights++;
          lightX += (i - n / 2) / k;
        }
        const dark = data[o]! < 45 && data[o + 1]! < 45 && data[o + 2]! < 50;
        if (!dark) continue;
        if (j < n / 2 - 2) above++;
        else if (j > n / 2 + 2) below++;
      }
    }
    return { above, below, lights, lightX: lights > 0 ? lightX / lights : 0 };
  }, at);
}

describe('pictures of the sprites on the path', () => {
  it('the car sits on the path heading right, heading down and heading left mirrored, never upside down', async () => {
    await withApp(openAppWithClock(), async ({ page, errors }) => {
      await loadPath(page, HOOK, { loop: 'once', speed: 200 });
      await page.getByRole('button', { name: 'Restart', exact: true }).click();
      await setPlaying(page, true);

      await driveUntil(page, (s) => s.x > 400);
      await run(page, 100);
      expect(await readoutText(page, 'Heading')).not.toContain('mirrored');
      // Standing on the path (the default anchor), the tyres are just above the path point.
      const right = await carPixels(page);
      expect(right.above).toBeGreaterThan(20);
      expect(right.below).toBeLessThan(right.above / 4);
      expect(right.lights).toBeGreaterThan(0);
      expect(right.lightX).toBeGreaterThan(15);
      await screenshot(page, 'car-heading-right');
      await closeUp(page, 'car-heading-right');

      await driveUntil(page, (s) => s.y > 300);
      const down = await readoutText(page, 'Heading');
      // The readout's default convention is the math one (counter-clockwise, y up): down the screen is −90°.
      expect(Math.abs(parseFloat(down) + 90)).toBeLessThan(10);
      await screenshot(page, 'car-heading-down');
      await closeUp(page, 'car-heading-down');

      await driveUntil(page, (s) => s.y > 440 && s.x < 400);
      expect(await readoutText(page, 'Heading')).toMatch(/^(180|-?17\d)° mirrored$/);
      const left = await carPixels(page);
      expect(left.above).toBeGreaterThan(20);
      expect(left.below).toBeLessThan(left.above / 4);
      expect(left.lights).toBeGreaterThan(0);
      expect(left.lightX).toBeLessThan(-15);
      await screenshot(page, 'car-heading-left-mirrored');
      await closeUp(page, 'car-heading-left-mirrored');

      // "Centred" puts the car's middle on the point: the tyres are below it again.
      await page.getByLabel('Sprite anchor').selectOption({ label: 'Centred' });
      await run(page, 50);
      const centred = await carPixels(page);
      expect(centred.below).toBeGreaterThan(20);
      expect(centred.above).toBeLessThan(centred.below / 4);
      await closeUp(page, 'car-centred');
      expect(errors).toEqual([]);
    });
  });

  it('the walker walks the path, mirrored on the way left', async () => {
    await withApp(openAppWithClock(), async ({ page, errors }) => {
      await loadPath(page, HOOK, { loop: 'once', speed: 120, sprite: 'walker' });
      await page.getByRole('button', { name: 'Restart', exact: true }).click();
      await setPlaying(page, true);
      await driveUntil(page, (s) => s.x > 300);
      await screenshot(page, 'walker-heading-right');
      await closeUp(page, 'walker-heading-right');
      await driveUntil(page, (s) => s.y > 440 && s.x < 500, 40_000);
      expect(await readoutText(page, 'Heading')).toContain('mirrored');
      await closeUp(page, 'walker-heading-left-mirrored');
      expect(errors).toEqual([]);
    });
  });

  it('the motion plots show s(t) and v(t) with a marker that moves while playing', async () => {
    await withApp(openAppWithClock(), async ({ page, errors }) => {
      await loadPath(page, HOOK, { loop: 'loop', speed: 200, profile: { kind: 'ease-in-out' } });
      await setPlaying(page, true);
      await run(page, 1500);
      const plots = page.getByRole('img', { name: 'Distance–time and speed–time plots' });
      await plots.scrollIntoViewIfNeeded();
      const pixels = () => plots.evaluate((c) => (c as HTMLCanvasElement).toDataURL());
      const before = await pixels();
      await run(page, 500);
      expect(await pixels()).not.toBe(before);
      await setPlaying(page, false);
      const paused = await pixels();
      await run(page, 500);
      expect(await pixels()).toBe(paused);
      mkdirSync(SCREENSHOT_DIR, { recursive: true });
      await page
        .getByRole('region', { name: 'Motion plots' })
        .screenshot({ path: join(SCREENSHOT_DIR, 'motion-plots.png') });
      expect(errors).toEqual([]);
    });
  });
});
