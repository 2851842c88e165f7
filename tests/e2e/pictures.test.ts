// Picture tests: the canvas (or the whole page) in fixed states, compared with committed baselines under
// tests/e2e/pictures/ by pixelmatch. `npm run test:update-pictures` (UPDATE_PICTURES=1) writes new
// baselines instead of comparing; on a mismatch the picture and a diff are saved under test-results/pictures/.
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Settings } from '../../src/document/types';
import { SPLINE_KINDS, type Point } from '../../src/spline/types';
import { closeBrowser, type AppPage } from './harness';
import { loadPath, openAppWithClock, run, setPlaying } from './carHelpers';

afterAll(closeBrowser);

const BASELINE_DIR = join(process.cwd(), 'tests', 'e2e', 'pictures');
const ACTUAL_DIR = join(process.cwd(), 'test-results', 'pictures');
const UPDATE = process.env.UPDATE_PICTURES === '1';
/** pixelmatch's per-pixel colour threshold ∈ [0, 1] (YIQ distance): anti-aliasing noise passes, a moved line does not. */
const THRESHOLD = 0.1;
/** The largest fraction of pixels that may differ beyond THRESHOLD. */
const MAX_DIFF_FRACTION = 0.002;

/**
 * Compares a PNG with the baseline `name`.png: at most MAX_DIFF_FRACTION of its pixels may differ. With
 * UPDATE_PICTURES=1 writes the baseline instead.
 */
function expectPicture(png: Buffer, name: string): void {
  const baseline = join(BASELINE_DIR, `${name}.png`);
  if (UPDATE) {
    mkdirSync(BASELINE_DIR, { recursive: true });
    writeFileSync(baseline, png);
    return;
  }
  mkdirSync(ACTUAL_DIR, { recursive: true });
  const actualPath = join(ACTUAL_DIR, `${name}.png`);
  if (!existsSync(baseline)) {
    writeFileSync(actualPath, png);
    throw new Error(
      `No baseline picture tests/e2e/pictures/${name}.png (this run's picture is ${actualPath}). ` +
        'Create it with `npm run test:update-pictures`, look at it, and commit it.',
    );
  }
  const expected = PNG.sync.read(readFileSync(baseline));
  const actual = PNG.sync.read(png);
  if (expected.width !== actual.width || expected.height !== actual.height) {
    writeFileSync(actualPath, png);
    throw new Error(
      `Picture ${name} is ${actual.width}×${actual.height} px, its baseline ${expected.width}×${expected.height} px ` +
        `(this run's picture: ${actualPath}). If the change is intended, renew it with \`npm run test:update-pictures\`.`,
    );
  }
  const { width, height } = actual;
  const diff = new PNG({ width, height });
  const differing = pixelmatch(expected.data, actual.data, diff.data, width, height, { threshold: THRESHOLD });
  if (differing / (width * height) > MAX_DIFF_FRACTION) {
    writeFileSync(actualPath, png);
    writeFileSync(join(ACTUAL_DIR, `${name}-diff.png`), PNG.sync.write(diff));
  }
  expect(
    differing / (width * height),
    `${name}: pixels differing from the baseline (see ${ACTUAL_DIR})`,
  ).toBeLessThanOrEqual(MAX_DIFF_FRACTION);
}

/** A wave across the canvas with a hump, so that closing it adds a visible chord. */
const WAVE: readonly Point[] = [
  { x: 100, y: 380 },
  { x: 230, y: 160 },
  { x: 380, y: 420 },
  { x: 520, y: 180 },
  { x: 640, y: 360 },
];

/** Left to right, then right to left lower down, then straight up the left side. */
const TOUR: readonly Point[] = [
  { x: 100, y: 150 },
  { x: 380, y: 150 },
  { x: 600, y: 150 },
  { x: 640, y: 300 },
  { x: 600, y: 450 },
  { x: 380, y: 450 },
  { x: 150, y: 450 },
  { x: 100, y: 300 },
  { x: 100, y: 120 },
];

/** Settings every picture starts from: what is shown, and a sprite that runs once at a fixed speed. */
const BASE: Partial<Settings> = {
  kind: 'cardinal',
  tension: 0.5,
  closed: false,
  showCurve: true,
  showMarkers: true,
  showPolygon: true,
  arcLength: true,
  sprite: 'car',
  loop: 'once',
  speed: 200,
  profile: { kind: 'uniform' },
};

/**
 * Loads `points` with `settings` and restarts the sprite; with `until`, plays it in 50 ms steps of the fake
 * clock until the Heading readout matches (the same steps on every run, so the same place), then pauses.
 */
async function show(page: Page, points: readonly Point[], settings: Partial<Settings>, until?: RegExp): Promise<void> {
  await setPlaying(page, false);
  await loadPath(page, points, { ...BASE, ...settings });
  await page.getByRole('button', { name: 'Restart', exact: true }).click();
  if (until) {
    await setPlaying(page, true);
    let t = 0;
    while (!until.test(await headingText(page))) {
      if ((t += 50) > 12_000) throw new Error(`the sprite never had a heading matching ${until.source}`);
      await run(page, 50, 50);
    }
    await setPlaying(page, false);
  }
  await run(page, 100, 50);
}

async function headingText(page: Page): Promise<string> {
  return ((await page.getByLabel('Heading', { exact: true }).textContent()) ?? '').trim();
}

/**
 * The canvas's pixels as a PNG, read from the canvas itself: a screenshot would show the last frame the
 * compositor presented, which under the paused fake clock can lag behind the canvas.
 */
async function canvasPicture(page: Page): Promise<Buffer> {
  const url = await page.getByLabel('Path editor').evaluate((c) => (c as HTMLCanvasElement).toDataURL('image/png'));
  return Buffer.from(url.slice(url.indexOf(',') + 1), 'base64');
}

describe('pictures of the canvas', () => {
  let app: AppPage;
  beforeAll(async () => {
    app = await openAppWithClock({ viewport: { width: 1100, height: 700 } });
  });
  afterAll(async () => {
    await app.context.close();
  });

  for (const kind of SPLINE_KINDS) {
    for (const closed of [false, true]) {
      const name = `curve-${kind}-${closed ? 'closed' : 'open'}`;
      it(`${kind}, ${closed ? 'closed' : 'open'}, looks as its baseline`, async () => {
        await show(app.page, WAVE, { kind, closed });
        expectPicture(await canvasPicture(app.page), name);
        expect(app.errors).toEqual([]);
      });
    }
  }

  // TOUR: along the top heading right, back along the bottom heading left, up the left side. The Heading
  // readout is in the default math convention (counter-clockwise from +x, y up): up the screen is +90°.
  const sprites: { name: string; sprite: Settings['sprite']; heading: RegExp }[] = [
    { name: 'car-heading-right', sprite: 'car', heading: /^0°$/u },
    { name: 'car-heading-left-mirrored', sprite: 'car', heading: /^180° mirrored$/u },
    { name: 'car-heading-up', sprite: 'car', heading: /^(8\d|9\d|10\d)°( mirrored)?$/u },
    { name: 'walker-heading-right', sprite: 'walker', heading: /^0°$/u },
    { name: 'walker-heading-left-mirrored', sprite: 'walker', heading: /^180° mirrored$/u },
  ];
  for (const s of sprites) {
    it(`the ${s.name.replaceAll('-', ' ')} looks as its baseline`, async () => {
      await show(app.page, TOUR, { sprite: s.sprite, showMarkers: false }, s.heading);
      expectPicture(await canvasPicture(app.page), s.name);
      expect(app.errors).toEqual([]);
    });
  }

  for (const arcLength of [true, false]) {
    const name = `markers-arc-length-${arcLength ? 'on' : 'off'}`;
    it(`markers with arc length ${arcLength ? 'on' : 'off'} look as their baseline`, async () => {
      const uneven = [
        { x: 100, y: 300 },
        { x: 160, y: 260 },
        { x: 620, y: 380 },
        { x: 680, y: 300 },
      ];
      await show(app.page, uneven, { arcLength, density: 8, showPolygon: false, sprite: 'walker' });
      expectPicture(await canvasPicture(app.page), name);
      expect(app.errors).toEqual([]);
    });
  }
});

describe('pictures of the page', () => {
  it('the phone layout (390 × 844) looks as its baseline', async () => {
    const app = await openAppWithClock({ viewport: { width: 390, height: 844 } });
    try {
      await show(
        app.page,
        WAVE.map((p) => ({ x: p.x * 0.5, y: p.y * 0.6 })),
        {},
        /^-?[1-9]\d°$/u,
      );
      await app.page.mouse.move(0, 0);
      // Real time (not the page's clock) for the compositor to present the last frame.
      await new Promise((r) => setTimeout(r, 300));
      expectPicture(await app.page.screenshot({ animations: 'disabled', caret: 'hide' }), 'phone-layout');
      expect(app.errors).toEqual([]);
    } finally {
      await app.context.close();
    }
  });
});
