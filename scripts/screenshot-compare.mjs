// `npm run screenshot:compare`: the README's pictures of the Compare fieldset, from the real app (the test
// build, for its document hook). One path, on a fake clock so the pictures are the same every time; each
// picture turns one compare tool on, scrolls the panel to the fieldset and saves docs/compare-<tool>.png.
import { mkdirSync } from 'node:fs';
import { withAppPage } from './app-page.mjs';

// Unevenly spaced points (short and long segments), so that equal steps of u are visibly not equal
// distances, and turns sharp enough that the kinds and tensions part.
const POINTS = [
  { x: 90, y: 520 },
  { x: 150, y: 420 },
  { x: 420, y: 300 },
  { x: 470, y: 420 },
  { x: 560, y: 560 },
  { x: 820, y: 330 },
  { x: 860, y: 250 },
];

await withAppPage({ viewport: { width: 1280, height: 800 }, clock: true }, async (page) => {
  await page.clock.pauseAt((await page.evaluate(() => Date.now())) + 500);
  await page.evaluate((points) => {
    const h = window.__pathlab;
    h.store.commit({ points, settings: { ...h.store.doc.settings, grain: 32, loop: 'loop', speed: 200 } });
  }, POINTS);
  const pause = page.getByRole('button', { name: 'Pause', exact: true });
  if ((await pause.count()) > 0) await pause.click();
  const box = page.getByRole('checkbox', { name: 'Ghost curves', exact: true });
  const show = async (locator) => {
    await locator.evaluate((e) => e.scrollIntoView({ block: 'center' }));
    await page.mouse.move(5, 795);
    await page.clock.runFor(100);
  };
  const save = async (name) => {
    const out = `docs/compare-${name}.png`;
    await page.screenshot({ path: out });
    console.log(`saved ${out}`);
  };
  mkdirSync('docs', { recursive: true });

  await box.check();
  await show(page.getByRole('group', { name: 'Compare', exact: true }));
  await save('ghosts');
  await box.uncheck();

  const sweep = page.getByRole('checkbox', { name: 'Tension sweep', exact: true });
  await sweep.check();
  await show(page.getByRole('group', { name: 'Compare', exact: true }));
  await save('sweep');
  await sweep.uncheck();

  await page.getByRole('checkbox', { name: 'Uniform-u car', exact: true }).check();
  await page.getByRole('button', { name: 'Restart', exact: true }).click();
  await page.getByRole('button', { name: 'Play', exact: true }).click();
  await page.clock.runFor(1300);
  await page.getByRole('button', { name: 'Pause', exact: true }).click();
  await show(page.getByRole('img', { name: 'Distance–time and speed–time plots' }));
  await save('uniform-car');
  await page.getByRole('checkbox', { name: 'Uniform-u car', exact: true }).uncheck();

  // The methods table times real work: the clock runs again (performance.now stands still on a paused one).
  await page.clock.resume();
  await page.getByRole('spinbutton', { name: 'Grain', exact: true }).fill('8');
  await page.getByRole('spinbutton', { name: 'Grain', exact: true }).press('Enter');
  await page.getByRole('button', { name: 'Compare arc-length methods', exact: true }).click();
  await show(page.getByRole('table', { name: 'Arc-length methods', exact: true }));
  await save('methods');
});
