// Helpers for the editor's browser tests: canvas pixels, the app's test hook, frames.
import type { BrowserContextOptions, Page } from 'playwright-core';
import type {} from '../../src/testHook';
import { openApp, openAppIn, prepare, type AppPage, type OpenOptions } from './harness';

export interface XY {
  x: number;
  y: number;
}

/** Five points across the canvas (CSS px), a wavy open path. */
export const FIVE: readonly XY[] = [
  { x: 120, y: 420 },
  { x: 260, y: 200 },
  { x: 420, y: 460 },
  { x: 580, y: 220 },
  { x: 740, y: 400 },
];

/**
 * `n` points in rows of 200, 6 px apart, drawn back and forth with a 3 px zigzag, rows 8 px apart from
 * (10, 10): a long drawn path that fills its part of the canvas (scripts/serpentine.mjs's LARGE_SPACING).
 */
export function longSerpentine(n: number): XY[] {
  const points: XY[] = [];
  for (let i = 0; i < n; i++) {
    const row = Math.floor(i / 200);
    const k = i % 200;
    points.push({ x: 10 + (row % 2 === 0 ? k : 199 - k) * 6, y: 10 + row * 8 + (k % 2) * 3 });
  }
  return points;
}

/** Opens the app (harness openApp), waits for the canvas and pauses the sprite, so the canvas holds still. */
export async function openEditor(options: OpenOptions = {}): Promise<AppPage> {
  return prepare(await openApp(options), editorReady);
}

/** Like openEditor, in a browser context made with `contextOptions` (touch, a device scale factor …). */
export async function openEditorWith(contextOptions: BrowserContextOptions): Promise<AppPage> {
  return prepare(await openAppIn(contextOptions), editorReady);
}

/** Waits for the canvas and pauses the sprite. */
async function editorReady(page: Page): Promise<void> {
  await page.getByLabel('Path editor').waitFor();
  await pausePlayback(page);
}

/** The curve's colour (src/render/theme.ts THEME.curve) and the markers'. */
export const CURVE_RGB: [number, number, number] = [0x0f, 0x8b, 0x7f];
export const MARKER_RGB: [number, number, number] = [0xe0, 0x60, 0x1f];
export const POINT_STROKE_RGB: [number, number, number] = [0x1d, 0x24, 0x33];

/** Waits until the app has drawn two more frames. */
export async function nextFrames(page: Page): Promise<void> {
  await page.evaluate(
    () =>
      new Promise<void>((r) =>
        requestAnimationFrame(() =>
          requestAnimationFrame(() => {
            r();
          }),
        ),
      ),
  );
}

/** The document's control points (world px). */
export async function docPoints(page: Page): Promise<XY[]> {
  return page.evaluate(() => window.__pathlab!.store.doc.points.map((p) => ({ x: p.x, y: p.y })));
}

/** The whole document, as JSON text (for exact comparisons). */
export async function docJSON(page: Page): Promise<string> {
  return page.evaluate(() => JSON.stringify(window.__pathlab!.store.doc));
}

/** The canvas's top-left corner in page CSS px. */
export async function canvasOrigin(page: Page): Promise<XY> {
  const box = await page.getByLabel('Path editor').boundingBox();
  if (!box) throw new Error('no canvas box');
  return { x: box.x, y: box.y };
}

/** The curve's sample at parameter u of segment `segment`, in canvas CSS px (view applied). */
export async function curvePoint(page: Page, segment: number, u: number): Promise<XY> {
  return page.evaluate(
    ([seg, uu]) => {
      const h = window.__pathlab!;
      const p = h.model.spline.point(seg!, uu!);
      const v = h.state.view;
      return { x: p.x * v.scale + v.offsetX, y: p.y * v.scale + v.offsetY };
    },
    [segment, u],
  );
}

/**
 * For each canvas point (CSS px), whether a pixel within `radius` px has colour `rgb` (each channel
 * within `tol`). Reads the canvas's device pixels.
 */
export async function colourNear(
  page: Page,
  points: XY[],
  rgb: [number, number, number],
  radius = 4,
  tol = 40,
): Promise<boolean[]> {
  return page.evaluate(
    ({ points, rgb, radius, tol }) => {
      const canvas = document.querySelector<HTMLCanvasElement>('#editor')!;
      const ctx = canvas.getContext('2d')!;
      const k = canvas.width / canvas.getBoundingClientRect().width;
      return points.map((p) => {
        const x0 = Math.round((p.x - radius) * k);
        const y0 = Math.round((p.y - radius) * k);
        const n = Math.round(2 * radius * k) + 1;
        const data = ctx.getImageData(x0, y0, n, n).data;
        for (let i = 0; i < data.length; i += 4) {
          if (
            Math.abs(data[i]! - rgb[0]) <= tol &&
            Math.abs(data[i + 1]! - rgb[1]) <= tol &&
            Math.abs(data[i + 2]! - rgb[2]) <= tol
          ) {
            return true;
          }
        }
        return false;
      });
    },
    { points, rgb, radius, tol },
  );
}

/** Counts the canvas's pixels of colour `rgb` (within `tol` per channel). */
export async function countColour(page: Page, rgb: [number, number, number], tol = 40): Promise<number> {
  return page.evaluate(
    ({ rgb, tol }) => {
      const canvas = document.querySelector<HTMLCanvasElement>('#editor')!;
      const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
      let count = 0;
      for (let i = 0; i < data.length; i += 4) {
        if (
          Math.abs(data[i]! - rgb[0]) <= tol &&
          Math.abs(data[i + 1]! - rgb[1]) <= tol &&
          Math.abs(data[i + 2]! - rgb[2]) <= tol
        ) {
          count++;
        }
      }
      return count;
    },
    { rgb, tol },
  );
}

/** A cheap fingerprint of the canvas's pixels, to tell whether the drawing changed. */
export async function canvasHash(page: Page): Promise<number> {
  return page.evaluate(() => {
    const canvas = document.querySelector<HTMLCanvasElement>('#editor')!;
    const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
    let h = 2166136261;
    for (let i = 0; i < data.length; i += 4) {
      h ^= data[i]! | (data[i + 1]! << 8) | (data[i + 2]! << 16);
      h = Math.imul(h, 16777619);
    }
    return h >>> 0;
  });
}

/** Drags FIVE's third point from (420, 460) in ten moves of (8, −20) to (500, 260), canvas CSS px. */
export async function dragThirdOfFive(page: Page): Promise<void> {
  const o = await canvasOrigin(page);
  await page.mouse.move(o.x + 420, o.y + 460);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) await page.mouse.move(o.x + 420 + 8 * k, o.y + 460 - 20 * k);
  await page.mouse.up();
}

/** Clicks at canvas CSS px (x, y). */
export async function clickCanvas(page: Page, p: XY, options: { alt?: boolean; double?: boolean } = {}): Promise<void> {
  const o = await canvasOrigin(page);
  if (options.alt) await page.keyboard.down('Alt');
  if (options.double) await page.mouse.dblclick(o.x + p.x, o.y + p.y);
  else await page.mouse.click(o.x + p.x, o.y + p.y);
  if (options.alt) await page.keyboard.up('Alt');
}

/** The number a readout's text starts with. */
export async function readoutNumber(page: Page, label: string): Promise<number> {
  const text = (await page.getByLabel(label, { exact: true }).textContent()) ?? '';
  return Number.parseFloat(text.replace(/,/g, ''));
}

/** Pauses the sprite if it plays (it starts playing unless reduced motion is asked for), so the canvas holds still. */
export async function pausePlayback(page: Page): Promise<void> {
  const pause = page.getByRole('button', { name: 'Pause', exact: true });
  if ((await pause.count()) > 0) await pause.click();
  await page.getByRole('button', { name: 'Play', exact: true }).waitFor();
}

/** Resolves once the static layer's redraw has not been under way for three frames in a row. */
export const layerSettled = (page: Page): Promise<void> =>
  page.evaluate(
    () =>
      new Promise<void>((resolve) => {
        let quiet = 0;
        const tick = () => {
          quiet = window.__pathlab!.staticPending() ? 0 : quiet + 1;
          if (quiet >= 3) resolve();
          else requestAnimationFrame(tick);
        };
        requestAnimationFrame(tick);
      }),
  );
