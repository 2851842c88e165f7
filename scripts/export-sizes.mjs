// `npm run measure:exports`: the size of every motion export of one demo path, and how long recording the
// video takes against its length. Builds and serves the test build, loads the path through the test hook,
// clicks each export button as a user would and prints what was downloaded (name, bytes, time), with the
// machine's load average (os.loadavg(), as `uptime` shows it) when each finished. Arguments, if any, pick
// the exports whose names contain them all (`npm run measure:exports -- video 1280x720`).
import { statSync } from 'node:fs';
import { loadavg } from 'node:os';
import { withAppPage } from './app-page.mjs';

// The demo path: a winding road across the canvas (world px), about 1,130 px long, with default settings.
const POINTS = [
  { x: 90, y: 460 },
  { x: 230, y: 230 },
  { x: 400, y: 370 },
  { x: 520, y: 120 },
  { x: 700, y: 180 },
  { x: 820, y: 390 },
];

await withAppPage({ viewport: { width: 1280, height: 800 }, failOnErrors: false }, async (page) => {
  await page.evaluate((points) => {
    const h = window.__pathlab;
    h.store.commit({ points, settings: h.store.doc.settings });
    h.state.selected = null;
  }, POINTS);
  const length = await page.evaluate(() => window.__pathlab.model.arc.length);
  const speed = await page.evaluate(() => window.__pathlab.store.doc.settings.speed);
  console.log(
    `Demo path: ${POINTS.length} points, ${length.toFixed(0)} px, ${speed} px/s, one traversal ${(length / speed).toFixed(2)} s.`,
  );
  const only = process.argv.slice(2).map((a) => a.toLowerCase());
  const save = async (button, options = {}) => {
    const what = [button, options.rate && `${options.rate} fps`, options.size].filter(Boolean).join(', ');
    if (only.length > 0 && !only.every((a) => what.toLowerCase().includes(a))) return;
    if (options.rate) await page.getByRole('combobox', { name: 'Frame rate', exact: true }).selectOption(options.rate);
    if (options.size) await page.getByRole('combobox', { name: 'Video size', exact: true }).selectOption(options.size);
    const start = performance.now();
    const [download] = await Promise.all([
      page.waitForEvent('download', { timeout: 600_000 }),
      page.getByRole('button', { name: button, exact: true }).click(),
    ]);
    const bytes = statSync(await download.path()).size;
    const seconds = (performance.now() - start) / 1000;
    const said = ((await page.getByRole('alert').textContent()) ?? '').trim();
    const load = loadavg()
      .map((l) => l.toFixed(2))
      .join(', ');
    console.log(
      `${what}: ${download.suggestedFilename()} ${(bytes / 1024).toFixed(1)} KiB in ${seconds.toFixed(1)} s ` +
        `(load average ${load}). ${said}`,
    );
  };
  // The document exports of the File section, for comparison.
  await save('Export JSON');
  await save('Export SVG');
  await save('Export PNG');
  // Share link is not a file: the link's length, in the Share URL box (and on the clipboard where allowed).
  if (only.length === 0 || only.every((a) => 'share link'.includes(a))) {
    await page.getByRole('button', { name: 'Share link', exact: true }).click();
    const box = page.getByLabel('Share URL', { exact: true });
    await box.waitFor();
    const link = await box.inputValue();
    const hash = new URL(link).hash.length;
    console.log(
      `Share link: ${link.length} characters (${(link.length / 1024).toFixed(1)} KiB), of which the hash ${hash}.`,
    );
  }
  await save('Export keyframes', { rate: '30' });
  await save('Keyframes JSON', { rate: '30' });
  await save('Export CSS animation');
  await save('Export SVG animation');
  await save('Record video', { rate: '30', size: 'canvas' });
  await save('Record video', { rate: '30', size: '1280x720' });
  await save('Record video', { rate: '60', size: '1920x1080' });
});
