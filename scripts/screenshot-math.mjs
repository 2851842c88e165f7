// `npm run screenshot:math`: the README's picture of the math view in the real app. Builds and serves the
// app, draws a wave of seven points by clicking on the canvas, plays the car on a fake clock (so the
// picture is the same every time), pauses, opens "Show math" with the curvature comb, selects point P₃ for
// the joint continuity, hovers along the curve to scrub u and saves docs/math-view.png.
import { mkdirSync } from 'node:fs';
import { withAppPage } from './app-page.mjs';

const OUT = 'docs/math-view.png';
// Canvas CSS px.
const CLICKS = [
  [70, 420],
  [200, 300],
  [330, 470],
  [460, 330],
  [590, 440],
  [720, 290],
  [850, 400],
];

await withAppPage({ viewport: { width: 1440, height: 1000 }, clock: true }, async (page) => {
  const canvas = page.getByLabel('Path editor');
  await page.clock.pauseAt((await page.evaluate(() => Date.now())) + 1000);
  const box = await canvas.boundingBox();
  for (const [x, y] of CLICKS) {
    await page.mouse.click(box.x + x, box.y + y);
    await page.clock.runFor(300); // past the double-click window
  }
  await page.getByRole('button', { name: 'Play', exact: true }).click();
  await page.clock.runFor(1500);
  await page.getByRole('button', { name: 'Pause', exact: true }).click();
  await page.getByRole('checkbox', { name: 'Show math', exact: true }).check();
  const region = page.getByRole('region', { name: 'Math', exact: true });
  await region.waitFor();
  await page.getByRole('checkbox', { name: 'Curvature comb', exact: true }).check();
  // Select P₃ (a click on the point), then hover on the curve between P₃ and P₄.
  const [x3, y3] = CLICKS[3];
  await page.mouse.click(box.x + x3, box.y + y3);
  await page.clock.runFor(300);
  const at = await page.evaluate(() => {
    const h = window.__pathlab;
    const p = h.model.spline.point(3, 0.4);
    const v = h.state.view;
    return { x: p.x * v.scale + v.offsetX, y: p.y * v.scale + v.offsetY };
  });
  await page.mouse.move(box.x + at.x, box.y + at.y);
  await page.clock.runFor(100);
  await page.getByRole('heading', { name: 'Math', exact: true }).evaluate((h) => h.scrollIntoView({ block: 'start' }));
  await page.clock.runFor(100);
  mkdirSync('docs', { recursive: true });
  await page.screenshot({ path: OUT });
});
console.log(`saved ${OUT}`);
