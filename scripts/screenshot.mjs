// `npm run screenshot`: the README's picture of the real app. Builds and serves the app, draws a demo path
// by clicking on the canvas as a user would, plays the car for a moment on a fake clock (so the picture is
// the same every time), pauses and saves docs/screenshot.png.
import { mkdirSync } from 'node:fs';
import { chromium } from 'playwright-core';
import { CHROMIUM_ARGS, findChromium, HOW_TO_GET_CHROMIUM } from './find-chromium.mjs';
import { serveBuiltApp } from './serve-app.mjs';

const OUT = 'docs/screenshot.png';
// A winding road across the canvas, in canvas CSS px.
const CLICKS = [
  [90, 560],
  [230, 330],
  [400, 470],
  [520, 200],
  [700, 260],
  [820, 470],
  [640, 640],
  [430, 660],
];

const executablePath = findChromium();
if (!executablePath) {
  console.error(HOW_TO_GET_CHROMIUM);
  process.exit(1);
}
const app = await serveBuiltApp();
const browser = await chromium.launch({ executablePath, headless: true, args: CHROMIUM_ARGS });
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await page.clock.install({ time: 1_000_000 });
  await page.goto(app.url);
  const canvas = page.getByLabel('Path editor');
  await canvas.waitFor();
  await page.clock.pauseAt(1_005_000);
  const box = await canvas.boundingBox();
  for (const [x, y] of CLICKS) {
    await page.mouse.click(box.x + x, box.y + y);
    await page.clock.runFor(300); // past the double-click window
  }
  await page.getByRole('button', { name: 'Play', exact: true }).click();
  await page.clock.runFor(2600);
  await page.getByRole('button', { name: 'Pause', exact: true }).click();
  await page.clock.runFor(100);
  await page.mouse.move(box.x + box.width - 5, box.y + 5);
  mkdirSync('docs', { recursive: true });
  await page.screenshot({ path: OUT });
  if (errors.length) throw new Error(`the page reported errors:\n${errors.join('\n')}`);
  console.log(`saved ${OUT}`);
} finally {
  await browser.close();
  await app.close();
}
