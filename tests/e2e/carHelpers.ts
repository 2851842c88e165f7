// Helpers for the car's browser tests: a fake clock (Playwright's page.clock), documents loaded through the
// test hook, readouts read as numbers.
import type { Page } from 'playwright-core';
import type {} from '../../src/testHook';
import type { Settings } from '../../src/document/types';
import type { Point } from '../../src/spline/types';
import { openApp, prepare, type AppPage, type OpenOptions } from './harness';

/** Opens the app on a fake clock that only moves when the test runs it (clock.runFor). */
export async function openAppWithClock(options: OpenOptions = {}): Promise<AppPage> {
  return prepare(await openApp({ ...options, clockTime: 1_000_000 }), async (page) => {
    await page.getByLabel('Path editor').waitFor();
    // Paused a moment after the page's own time, however long the load took on a busy machine.
    await page.clock.pauseAt((await page.evaluate(() => Date.now())) + 5000);
  });
}

/** Loads a document with these points and settings (over the defaults) through the store, as one edit. */
export async function loadPath(page: Page, points: readonly Point[], settings: Partial<Settings> = {}): Promise<void> {
  await page.evaluate(
    ({ points, settings }) => {
      const h = window.__pathlab!;
      h.store.commit({ points, settings: { ...h.store.doc.settings, ...settings } });
    },
    { points, settings },
  );
}

/** A readout's text. */
export async function readoutText(page: Page, name: string): Promise<string> {
  return ((await page.getByLabel(name, { exact: true }).textContent()) ?? '').trim();
}

/** A readout's leading number (each readout's text starts with it). */
export async function readout(page: Page, name: string): Promise<number> {
  return parseFloat(await readoutText(page, name));
}

/** Presses the Play/Pause button until the app is in the wanted state. */
export async function setPlaying(page: Page, playing: boolean): Promise<void> {
  const name = playing ? 'Play' : 'Pause';
  const button = page.getByRole('button', { name, exact: true });
  if ((await button.count()) > 0) await button.click();
  await page.getByRole('button', { name: playing ? 'Pause' : 'Play', exact: true }).waitFor();
}

/** Runs the fake clock by `ms` in steps of `step` ms (each step fires the due animation frames). */
export async function run(page: Page, ms: number, step = 1000): Promise<void> {
  for (let left = ms; left > 0; left -= step) await page.clock.runFor(Math.min(step, left));
}

/** The sprite as last drawn (world px, radians), from the test hook. */
export async function sprite(
  page: Page,
): Promise<{ x: number; y: number; angle: number; mirrored: boolean; distance: number }> {
  return page.evaluate(() => {
    const a = window.__pathlab!.animation;
    const s = a.pose;
    return { x: s.x, y: s.y, angle: s.angle, mirrored: s.mirrored, distance: a.position.distance };
  });
}

/** The sprite's position on screen, canvas CSS px. */
export async function spriteOnScreen(page: Page): Promise<{ x: number; y: number }> {
  return page.evaluate(() => {
    const h = window.__pathlab!;
    const s = h.animation.pose;
    const v = h.state.view;
    return { x: s.x * v.scale + v.offsetX, y: s.y * v.scale + v.offsetY };
  });
}

/** A long gentle wave across the canvas, heading right, about 900 px long. */
export const WAVE: readonly Point[] = [
  { x: 80, y: 380 },
  { x: 300, y: 300 },
  { x: 520, y: 420 },
  { x: 740, y: 320 },
  { x: 900, y: 380 },
];

/** Runs right along the top, turns round, and runs left along the bottom. */
export const U_TURN: readonly Point[] = [
  { x: 100, y: 200 },
  { x: 350, y: 200 },
  { x: 600, y: 200 },
  { x: 720, y: 300 },
  { x: 600, y: 400 },
  { x: 350, y: 400 },
  { x: 100, y: 400 },
];
