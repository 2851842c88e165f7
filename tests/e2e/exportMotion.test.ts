import { join } from 'node:path';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { inject } from 'vitest';
import type { Page } from 'playwright-core';
import { distanceFraction, pathPosition, traversalDuration } from '../../src/motion';
import { loadPath } from './carHelpers';
import { appDrawing, crop, documentAndPath, download, frameState } from './exportMotionHelpers';
import { SCREENSHOT_DIR, closeBrowser, openApp, type AppPage } from './harness';
import { mkdirSync, writeFileSync } from 'node:fs';

afterAll(closeBrowser);

const exact = { exact: true } as const;
const MEDIABUNNY = join(process.cwd(), 'node_modules/mediabunny/dist/bundles/mediabunny.min.cjs');
const DATED = /^pathlab-[a-z]+-\d{4}-\d{2}-\d{2}\.[a-z0-9]+$/;

/** A short S across the canvas, ~430 px. */
const SHORT = [
  { x: 80, y: 300 },
  { x: 200, y: 180 },
  { x: 340, y: 320 },
  { x: 470, y: 200 },
];

async function alertText(page: Page): Promise<string> {
  return ((await page.getByRole('alert').textContent()) ?? '').trim();
}

interface Decoded {
  duration: number;
  frames: number;
  width: number;
  height: number;
  /** RGBA of the frame shown at `at` s, base64. */
  rgba: string;
}

/**
 * Decodes `bytes` with Mediabunny in a page of the app's origin (WebCodecs needs a secure context; the page
 * has no CSP, so the library's script can be added to it) and returns its duration, frame count, size and
 * the pixels of the frame shown at `at` s.
 */
async function decode(page: Page, bytes: Buffer, at: number): Promise<Decoded> {
  const url = new URL('decode-test.html', inject('baseURL')).href;
  const decoder = await page.context().newPage();
  await decoder.route(url, (route) =>
    route.fulfill({ contentType: 'text/html', body: '<!doctype html><title>decode</title>' }),
  );
  await decoder.goto(url);
  await decoder.addScriptTag({ path: MEDIABUNNY });
  const result = await decoder.evaluate(
    async ({ b64, at }) => {
      const M = (window as unknown as { Mediabunny: typeof import('mediabunny') }).Mediabunny;
      const raw = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
      const input = new M.Input({ source: new M.BufferSource(raw.buffer), formats: M.ALL_FORMATS });
      const track = (await input.getPrimaryVideoTrack())!;
      const duration = await input.computeDuration();
      let frames = 0;
      const sink = new M.EncodedPacketSink(track);
      for await (const packet of sink.packets()) if (packet.byteLength > 0) frames++;
      const wrapped = (await new M.CanvasSink(track).getCanvas(at))!;
      const c = wrapped.canvas as HTMLCanvasElement;
      const data = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
      let binary = '';
      for (let i = 0; i < data.length; i += 0x8000) binary += String.fromCharCode(...data.subarray(i, i + 0x8000));
      return {
        duration,
        frames,
        width: await track.getDisplayWidth(),
        height: await track.getDisplayHeight(),
        rgba: btoa(binary),
      };
    },
    { b64: bytes.toString('base64'), at },
  );
  await decoder.close();
  return result;
}

function savePng(name: string, rgba: Buffer, width: number, height: number): void {
  const dir = join(process.cwd(), 'test-results', 'screenshots');
  mkdirSync(dir, { recursive: true });
  const png = new PNG({ width, height });
  rgba.copy(png.data);
  writeFileSync(join(dir, `${name}.png`), PNG.sync.write(png));
}

describe('motion exports', () => {
  // One app for these tests (each loads its own path): opening one is the slow part on a busy machine.
  let app: AppPage;
  beforeAll(async () => {
    app = await openApp({ viewport: { width: 900, height: 560 } });
  });
  afterAll(async () => {
    await app.context.close();
  });

  it('records one traversal frame by frame: the file decodes to its duration, frames, size and drawing', async () => {
    const { page, errors } = app;
    errors.length = 0;
    await loadPath(page, SHORT, { speed: 300, loop: 'once', profile: { kind: 'ease-in-out' } });
    await page.getByRole('combobox', { name: 'Frame rate', ...exact }).selectOption('24');
    await page.getByRole('combobox', { name: 'Video size', ...exact }).selectOption('canvas');
    const { doc, model } = await documentAndPath(page);
    const file = await download(page, () => page.getByRole('button', { name: 'Record video', ...exact }).click());
    expect(file.name).toMatch(DATED);
    expect(file.name).toMatch(/^pathlab-video-.*\.(mp4|webm)$/);

    const T = traversalDuration(doc.settings, model.arc.length);
    const count = Math.ceil(T * 24 - 1e-9) + 1;
    const k = Math.floor(count / 2);
    const decoded = await decode(page, file.bytes, (k + 0.5) / 24);
    const canvas = await page.getByLabel('Path editor').evaluate((c) => ({
      width: (c as HTMLCanvasElement).width,
      height: (c as HTMLCanvasElement).height,
    }));
    expect(decoded.frames).toBe(count);
    expect(decoded.duration).toBeCloseTo(count / 24, 3);
    expect(decoded.width).toBe(2 * Math.round(canvas.width / 2));
    expect(decoded.height).toBe(2 * Math.round(canvas.height / 2));

    // The middle frame is the app's own drawing of t = k / 24; a frame a quarter of the run away is not.
    const { width, height } = decoded;
    const video = Buffer.from(decoded.rgba, 'base64');
    const mismatch = async (frame: number): Promise<number> => {
      const app = await appDrawing(page, frameState(doc, model, 24, frame));
      const mine = crop(app.rgba, app.width, width, height);
      if (frame === k) savePng('export-video-app-frame', mine, width, height);
      return pixelmatch(video, mine, undefined, width, height, { threshold: 0.1 });
    };
    savePng('export-video-decoded-frame', video, width, height);
    const same = await mismatch(k);
    const other = await mismatch(k + Math.floor(count / 4));
    expect(same).toBeLessThan(0.002 * width * height);
    expect(other).toBeGreaterThan(4 * same + 200);
    expect(errors).toEqual([]);
  });

  it('Cancel stops a recording, saves nothing and leaves the document as it was', async () => {
    const { page } = app;
    await loadPath(page, SHORT, { speed: 20, loop: 'loop' });
    const before = await page.evaluate(() => JSON.stringify(window.__pathlab!.store.doc));
    await page.getByRole('combobox', { name: 'Frame rate', ...exact }).selectOption('60');
    await page.getByRole('combobox', { name: 'Video size', ...exact }).selectOption('1920x1080');
    let downloads = 0;
    page.on('download', () => downloads++);
    await page.getByRole('button', { name: 'Record video', ...exact }).click();
    const bar = page.getByRole('progressbar', { name: 'Recording', ...exact });
    await bar.waitFor();
    await page.waitForFunction(() => Number(document.querySelector('progress')?.value) > 0);
    await page.locator('.pl-file').screenshot({ path: join(SCREENSHOT_DIR, 'export-motion-recording.png') });
    await page.getByRole('button', { name: 'Cancel', ...exact }).click();
    await bar.waitFor({ state: 'hidden' });
    expect(await alertText(page)).toMatch(/cancelled/i);
    expect(downloads).toBe(0);
    expect(await page.evaluate(() => JSON.stringify(window.__pathlab!.store.doc))).toBe(before);
  });

  it('without WebCodecs, Record video says so in the alert and changes nothing', async () => {
    const { page } = app;
    await loadPath(page, SHORT);
    const before = await page.evaluate(() => JSON.stringify(window.__pathlab!.store.doc));
    // A browser without WebCodecs: the page's VideoEncoder taken away (and given back afterwards).
    await page.evaluate(() => {
      const w = window as { VideoEncoder?: unknown; savedEncoder?: unknown };
      w.savedEncoder = w.VideoEncoder;
      delete w.VideoEncoder;
    });
    let downloads = 0;
    page.on('download', () => downloads++);
    await page.getByRole('button', { name: 'Record video', ...exact }).click();
    await page.waitForFunction(() => /WebCodecs/.test(document.querySelector('[role="alert"]')?.textContent ?? ''));
    await page.evaluate(() => {
      const w = window as { VideoEncoder?: unknown; savedEncoder?: unknown };
      w.VideoEncoder = w.savedEncoder;
    });
    expect(await alertText(page)).toMatch(/cannot encode video/);
    expect(downloads).toBe(0);
    expect(await page.evaluate(() => JSON.stringify(window.__pathlab!.store.doc))).toBe(before);
  });

  it('the CSS animation page and the SVG animation, paused at 50 instants, have the sprite within 1 px of Pathlab at each', async () => {
    const { page, context } = app;
    // Right, round a U-turn and back left (the mirror flips), there and back, easing in and out.
    const U = [
      { x: 100, y: 150 },
      { x: 330, y: 130 },
      { x: 430, y: 250 },
      { x: 300, y: 360 },
      { x: 90, y: 330 },
    ];
    await loadPath(page, U, { speed: 400, loop: 'ping-pong', profile: { kind: 'ease-in-out' } });
    const { doc, model } = await documentAndPath(page);
    const file = await download(page, () =>
      page.getByRole('button', { name: 'Export CSS animation', ...exact }).click(),
    );
    expect(file.name).toMatch(DATED);
    expect(file.name).toMatch(/^pathlab-animation-.*\.html$/);
    const html = file.bytes.toString('utf8');
    expect(html).not.toMatch(/<script/i);
    expect(html).toContain('offset-path: path("M');

    const D = model.arc.length / doc.settings.speed;
    const T = traversalDuration(doc.settings, model.arc.length);
    const times = Array.from({ length: 50 }, (_, i) => ((i + 0.37) / 50) * T);
    const viewer = await context.newPage();
    await viewer.setContent(html);
    const centres = await viewer.evaluate((ts) => {
      const sprite = document.querySelector('.pathlab-sprite')!;
      const world = document.querySelector('.pathlab-world')!;
      const animations = document.getAnimations();
      return ts.map((t) => {
        for (const a of animations) {
          a.pause();
          a.currentTime = t * 1000;
        }
        const r = sprite.getBoundingClientRect();
        const o = world.getBoundingClientRect();
        return { x: r.x + r.width / 2 - o.x, y: r.y + r.height / 2 - o.y, n: animations.length };
      });
    }, times);
    await viewer.close();
    let worst = 0;
    times.forEach((t, i) => {
      // Pathlab's position at t: the profile over each leg, there and back.
      const lap = Math.floor(t / D);
      const f = distanceFraction(doc.settings.profile, t / D - lap);
      const p = pathPosition(model.arc, model.spline, doc.settings.arcLength, lap % 2 === 1 ? 1 - f : f);
      worst = Math.max(worst, Math.hypot(centres[i]!.x - p.x, centres[i]!.y - p.y));
    });
    expect(centres[0]!.n).toBe(3);
    expect(worst).toBeLessThan(1);

    // The SVG animation (animateMotion), paused at the same instants through SVG's own clock.
    const svgFile = await download(page, () =>
      page.getByRole('button', { name: 'Export SVG animation', ...exact }).click(),
    );
    expect(svgFile.name).toMatch(/^pathlab-animation-\d{4}-\d{2}-\d{2}\.svg$/);
    const svgViewer = await context.newPage();
    await svgViewer.setContent(svgFile.bytes.toString('utf8').replace(/^<\?xml[^>]*>/, ''));
    const svgCentres = await svgViewer.evaluate((ts) => {
      const svg = document.querySelector('svg')!;
      const image = svg.querySelector('image')!;
      const [x0, y0] = svg.getAttribute('viewBox')!.split(' ').map(Number) as [number, number];
      svg.pauseAnimations();
      return ts.map((t) => {
        svg.setCurrentTime(t);
        const r = image.getBoundingClientRect();
        const o = svg.getBoundingClientRect();
        return { x: r.x + r.width / 2 - o.x + x0, y: r.y + r.height / 2 - o.y + y0 };
      });
    }, times);
    await svgViewer.close();
    let svgWorst = 0;
    times.forEach((t, i) => {
      const lap = Math.floor(t / D);
      const f = distanceFraction(doc.settings.profile, t / D - lap);
      const p = pathPosition(model.arc, model.spline, doc.settings.arcLength, lap % 2 === 1 ? 1 - f : f);
      svgWorst = Math.max(svgWorst, Math.hypot(svgCentres[i]!.x - p.x, svgCentres[i]!.y - p.y));
    });
    expect(svgWorst).toBeLessThan(1);

    // Copy CSS: just the style and the markup.
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    await page.getByRole('button', { name: 'Copy CSS', ...exact }).click();
    await page.waitForFunction(() => /Copied/.test(document.querySelector('[role="alert"]')?.textContent ?? ''));
    const copied = await page.evaluate(() => navigator.clipboard.readText());
    expect(copied).toMatch(/^<style>/);
    expect(copied).toContain('class="pathlab-stage"');
    expect(copied).not.toMatch(/<html|<script/i);
  });

  it('Export keyframes and Keyframes JSON save one traversal at the frame rate', async () => {
    const { page } = app;
    await loadPath(page, SHORT, { speed: 250, loop: 'ping-pong' });
    await page.getByRole('combobox', { name: 'Frame rate', ...exact }).selectOption('30');
    const { doc, model } = await documentAndPath(page);
    const csv = await download(page, () => page.getByRole('button', { name: 'Export keyframes', ...exact }).click());
    expect(csv.name).toMatch(DATED);
    expect(csv.name).toMatch(/^pathlab-keyframes-.*\.csv$/);
    const rows = csv.bytes.toString('utf8').trim().split('\r\n');
    expect(rows[0]).toBe('t,s,x,y,angle,mirrored,speed');
    const T = traversalDuration(doc.settings, model.arc.length);
    expect(rows.length - 1).toBe(Math.ceil(T * 30 - 1e-9));
    const json = await download(page, () => page.getByRole('button', { name: 'Keyframes JSON', ...exact }).click());
    expect(json.name).toMatch(/^pathlab-keyframes-.*\.json$/);
    const parsed = JSON.parse(json.bytes.toString('utf8')) as { fps: number; frames: { t: number; s: number }[] };
    expect(parsed.fps).toBe(30);
    expect(parsed.frames.length).toBe(rows.length - 1);
    expect(parsed.frames[5]!.s).toBeCloseTo(Number(rows[6]!.split(',')[1]), 5);
  });
});
