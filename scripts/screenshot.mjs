// `npm run screenshot`: the README's picture of the real app. Builds and serves the app, draws a demo path
// by clicking on the canvas as a user would, plays the car for a moment on a fake clock (so the picture is
// the same every time), pauses and saves docs/screenshot.png.
import { mkdirSync } from 'node:fs';
import { withAppPage } from './app-page.mjs';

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

await withAppPage({ viewport: { width: 1280, height: 800 }, clock: true }, async (page) => {
  const canvas = page.getByLabel('Path editor');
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
});
console.log(`saved ${OUT}`);
