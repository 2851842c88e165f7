// Helpers for the motion exports' browser tests: the document rebuilt in Node (the same math the app runs),
// downloads read back, and the app put at an instant of a traversal through the test hook.
import { readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import type {} from '../../src/testHook';
import type { PathDocument } from '../../src/document/types';
import { createTraversal, type AnimationState } from '../../src/motion';
import { createPathModel, type PathModel } from '../../src/path';
import { FULL_MATH } from '../helpers/fullMath';

/** The app's document, and its path model rebuilt in Node. */
export async function documentAndPath(page: Page): Promise<{ doc: PathDocument; model: PathModel }> {
  const doc = await page.evaluate(() => JSON.parse(JSON.stringify(window.__pathlab!.store.doc)) as PathDocument);
  const model = createPathModel(FULL_MATH);
  model.update(doc);
  return { doc, model };
}

/** Clicks `button` and returns the download it starts, with its bytes. */
export async function download(page: Page, click: () => Promise<void>): Promise<{ name: string; bytes: Buffer }> {
  const [d] = await Promise.all([page.waitForEvent('download', { timeout: 50_000 }), click()]);
  return { name: d.suggestedFilename(), bytes: readFileSync(await d.path()) };
}

/** The state of frame k of one traversal at `fps`, stepped in Node exactly as the exporter steps it. */
export function frameState(doc: PathDocument, model: PathModel, fps: number, k: number): AnimationState {
  const traversal = createTraversal(doc.settings, model, fps);
  let state = traversal.frame(0);
  for (let i = 1; i <= k; i++) state = traversal.frame(i);
  return JSON.parse(JSON.stringify(state)) as AnimationState;
}

/**
 * Puts the app's sprite where `state` has it (clock, heading and mirror), paused, draws one frame and
 * returns the editor canvas's pixels (RGBA, device px) with its size.
 */
export async function appDrawing(
  page: Page,
  state: AnimationState,
): Promise<{ width: number; height: number; rgba: Buffer }> {
  const out = await page.evaluate(async (s) => {
    const a = window.__pathlab!.animation as AnimationState;
    Object.assign(a.clock, { ...s.clock, playing: false });
    Object.assign(a.heading, s.heading);
    a.headingValid = true;
    a.shown = true;
    a.lastNow = Number.NaN;
    // One frame; the paused clock then holds still.
    window.__pathlab!.requestRender();
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    const canvas = document.querySelector<HTMLCanvasElement>('#editor')!;
    const ctx = canvas.getContext('2d')!;
    const data = ctx.getImageData(0, 0, canvas.width, canvas.height).data;
    let binary = '';
    for (let i = 0; i < data.length; i += 0x8000) binary += String.fromCharCode(...data.subarray(i, i + 0x8000));
    return { width: canvas.width, height: canvas.height, rgba: btoa(binary) };
  }, state);
  return { width: out.width, height: out.height, rgba: Buffer.from(out.rgba, 'base64') };
}

/** The top-left `width` × `height` of an RGBA image `stride` px wide. */
export function crop(rgba: Buffer, stride: number, width: number, height: number): Buffer {
  const out = Buffer.alloc(width * height * 4);
  for (let y = 0; y < height; y++) rgba.copy(out, y * width * 4, y * stride * 4, (y * stride + width) * 4);
  return out;
}
