// The "Compare" fieldset in the real app: each toggle draws where its curves or its car are, the uniform-u
// car keeps equal steps of u at the target's average speed, and the methods table answers to the grain.
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import type {} from '../../src/testHook';
import { TENSION_SWEEP } from '../../src/spline/compareCurves';
import { SPLINE_KINDS } from '../../src/spline/types';
import { SPLINE_KIND_LABELS } from '../../src/ui/optionLabels';
import { loadPath, readout, run, setPlaying, WAVE } from './carHelpers';
import { closeBrowser, openApp, prepare, screenshot, withApp, type AppPage } from './harness';

afterAll(closeBrowser);

type XY = { x: number; y: number };

/**
 * The app on a fake clock that moves only when the test runs it, paused a moment after the page's own
 * time however long the load took (a fixed pause time can already be past on a busy machine).
 */
async function openAppWithClock(): Promise<AppPage> {
  return prepare(await openApp({ clockTime: 1_000_000 }), async (page) => {
    await page.getByLabel('Path editor').waitFor();
    await page.clock.pauseAt((await page.evaluate(() => Date.now())) + 500);
  });
}

/** A fingerprint of the canvas pixels in a 9×9 CSS px box around each point. */
async function boxHashes(page: Page, points: readonly XY[]): Promise<number[]> {
  return page.evaluate((points) => {
    const canvas = document.querySelector<HTMLCanvasElement>('#editor')!;
    const ctx = canvas.getContext('2d')!;
    const k = canvas.width / canvas.getBoundingClientRect().width;
    return points.map((p) => {
      const n = Math.round(9 * k);
      const data = ctx.getImageData(Math.round((p.x - 4.5) * k), Math.round((p.y - 4.5) * k), n, n).data;
      let h = 2166136261;
      for (let i = 0; i < data.length; i++) h = Math.imul(h ^ data[i]!, 16777619);
      return h >>> 0;
    });
  }, points);
}

/** Whether a pixel within 4 CSS px of each point is near `rgb` (each channel within `tol`). */
async function colourNear(page: Page, points: readonly XY[], rgb: readonly number[], tol: number): Promise<boolean[]> {
  return page.evaluate(
    ({ points, rgb, tol }) => {
      const canvas = document.querySelector<HTMLCanvasElement>('#editor')!;
      const ctx = canvas.getContext('2d')!;
      const k = canvas.width / canvas.getBoundingClientRect().width;
      return points.map((p) => {
        const n = Math.round(9 * k);
        const data = ctx.getImageData(Math.round((p.x - 4.5) * k), Math.round((p.y - 4.5) * k), n, n).data;
        for (let i = 0; i < data.length; i += 4) {
          if ([0, 1, 2].every((c) => Math.abs(data[i + c]! - rgb[c]!) <= tol)) return true;
        }
        return false;
      });
    },
    { points, rgb, tol },
  );
}

/**
 * Points of the curve the document's points make under other `settings`, in canvas CSS px, at u = 0.3 … 0.7
 * of each inner segment: the app's own spline, by committing those settings and undoing them.
 */
async function curvePointsOf(page: Page, settings: Record<string, unknown>): Promise<XY[]> {
  return page.evaluate((settings) => {
    const h = window.__pathlab!;
    const before = h.store.doc;
    h.store.commit({ points: before.points, settings: { ...before.settings, ...settings } });
    const v = h.state.view;
    const out: { x: number; y: number }[] = [];
    const spline = h.model.spline;
    for (let s = 1; s < spline.segmentCount - 1; s++) {
      for (let u = 0.3; u <= 0.71; u += 0.1) {
        const p = spline.point(s, u);
        out.push({ x: p.x * v.scale + v.offsetX, y: p.y * v.scale + v.offsetY });
      }
    }
    h.store.undo();
    return out;
  }, settings);
}

/** Distance (canvas CSS px) from each point to the nearest sample of the document's own curve. */
async function distanceToPath(page: Page, points: readonly XY[]): Promise<number[]> {
  return page.evaluate((points) => {
    const h = window.__pathlab!;
    const v = h.state.view;
    const s = h.model.samples;
    return points.map((p) => {
      let best = Infinity;
      for (let k = 0; k < s.length; k += 2) {
        best = Math.min(best, Math.hypot(s[k]! * v.scale + v.offsetX - p.x, s[k + 1]! * v.scale + v.offsetY - p.y));
      }
      return best;
    });
  }, points);
}

/** `rgb` at opacity a over white. */
function overWhite(rgb: readonly number[], a: number): number[] {
  return rgb.map((c) => Math.round(a * c + (1 - a) * 255));
}

async function paused(page: Page): Promise<void> {
  await loadPath(page, WAVE, { grain: 32, showMarkers: false });
  await setPlaying(page, false);
  await run(page, 50, 25);
}

/** The points where a ghost or sweep curve lies at least 6 px away from the drawn path. */
async function awayFromPath(page: Page, settings: Record<string, unknown>): Promise<XY[]> {
  const points = await curvePointsOf(page, settings);
  const distances = await distanceToPath(page, points);
  return points.filter((_, k) => distances[k]! >= 6);
}

describe('the Compare fieldset', () => {
  it('a failed load of the tools says so in the alert, unchecks the box and is tried again', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      await loadPath(page, WAVE);
      // The network drops the tools' chunk (its modulepreload and its import) until it comes back.
      let offline = true;
      await page.route(/compareView[^/]*\.js$/, (route) => (offline ? route.abort() : route.continue()));
      const ghosts = page.getByRole('checkbox', { name: 'Ghost curves', exact: true });
      // A click, not check(): check() clicks again when the box does not stay checked.
      await ghosts.click();
      await expect
        .poll(() => page.getByRole('alert').first().textContent())
        .toMatch(/compare tools could not be loaded/);
      await expect.poll(() => ghosts.isChecked()).toBe(false);
      const points = await page.evaluate(() => window.__pathlab!.store.doc.points.length);
      expect(points).toBe(WAVE.length);
      // Back online, the next use loads them.
      offline = false;
      await ghosts.check();
      await page.getByRole('list', { name: /Ghost curves/ }).waitFor();
      // The refused request is the only error.
      expect(new Set(errors)).toEqual(new Set(['console: Failed to load resource: net::ERR_FAILED']));
    });
  });

  it(
    'Ghost curves and Tension sweep load on first use and draw their curves in their legend colours',
    { timeout: 120_000 },
    async () => {
      await withApp(openAppWithClock(), async ({ page, errors }) => {
        const chunks: string[] = [];
        page.on('request', (r) => {
          if (/compareView[^/]*\.js$/.test(r.url())) chunks.push(r.url());
        });
        const fieldset = page.getByRole('group', { name: 'Compare', exact: true });
        for (const name of ['Ghost curves', 'Tension sweep', 'Uniform-u car']) {
          expect(await fieldset.getByRole('checkbox', { name, exact: true }).isChecked()).toBe(false);
        }
        const button = fieldset.getByRole('button', { name: 'Compare arc-length methods', exact: true });
        await expect(button.count()).resolves.toBe(1);
        expect(await page.getByRole('list', { name: /Tension sweep/ }).count()).toBe(0);
        await paused(page);
        const bspline = await awayFromPath(page, { kind: 'b-spline' });
        expect(bspline.length).toBeGreaterThan(4);
        const before = await boxHashes(page, bspline);
        expect(chunks).toEqual([]);
        await page.getByRole('checkbox', { name: 'Ghost curves', exact: true }).check();
        await run(page, 50, 25);
        await page.getByRole('list', { name: /Ghost curves/ }).waitFor();
        expect(chunks.length).toBe(1);
        // The tools arrive asynchronously: draw a frame after them (the fake clock runs only when told).
        await run(page, 50, 25);
        const after = await boxHashes(page, bspline);
        // Every box on the B-spline ghost changed, and it shows the B-spline's colour (dashed, 80% opacity).
        expect(after.filter((h, k) => h !== before[k]).length).toBe(bspline.length);
        const legend = page.getByRole('list', { name: /Ghost curves/ });
        const items = await legend.getByRole('listitem').allTextContents();
        const ghosts = SPLINE_KINDS.filter((k) => k !== 'cardinal').map((k) => SPLINE_KIND_LABELS[k]);
        for (const label of ghosts) expect(items).toContain(label);
        expect(items).not.toContain(SPLINE_KIND_LABELS.cardinal);
        expect(items.join(' ')).toMatch(/Blended Parabolas lies exactly on Cardinal τ = 0\.5/);
        const swatch = await legend
          .getByRole('listitem')
          .filter({ hasText: SPLINE_KIND_LABELS['b-spline'] })
          .locator('span')
          .first()
          .evaluate((e) => getComputedStyle(e).borderTopColor);
        const rgb = swatch.match(/\d+/g)!.slice(0, 3).map(Number);
        const near = await colourNear(page, bspline, overWhite(rgb, 0.8), 45);
        expect(near.filter(Boolean).length).toBeGreaterThanOrEqual(bspline.length - 1);
        await screenshot(page, 'compare-ghosts');
        // Unchecked, the path is drawn as before.
        await page.getByRole('checkbox', { name: 'Ghost curves', exact: true }).uncheck();
        await run(page, 50, 25);
        expect(await boxHashes(page, bspline)).toEqual(before);

        // A moved point (one drag step) redraws the ghosts along with the path.
        await page.getByRole('checkbox', { name: 'Ghost curves', exact: true }).check();
        await run(page, 50, 25);
        const rebuilds = await page.evaluate(() => window.__pathlab!.staticRebuilds());
        await page.evaluate(() => {
          const h = window.__pathlab!;
          const points = h.store.doc.points.map((p, i) => (i === 2 ? { x: p.x, y: p.y + 60 } : p));
          h.store.commit({ ...h.store.doc, points }, { change: { kind: 'point', index: 2 } });
        });
        await run(page, 50, 25);
        expect(await page.evaluate(() => window.__pathlab!.staticRebuilds())).toBeGreaterThan(rebuilds);
        const moved = await awayFromPath(page, { kind: 'b-spline' });
        const withGhost = await boxHashes(page, moved);
        await page.getByRole('checkbox', { name: 'Ghost curves', exact: true }).uncheck();
        await run(page, 50, 25);
        const withoutGhost = await boxHashes(page, moved);
        expect(withoutGhost.filter((h, k) => h !== withGhost[k]).length).toBe(moved.length);

        // Tension sweep: Cardinal at τ = 0, 0.2, 0.5 and 1.2 in graded colours, with a legend.
        const wide = await awayFromPath(page, { tension: 1.2 });
        const straight = await awayFromPath(page, { tension: 0 });
        expect(wide.length).toBeGreaterThan(4);
        expect(straight.length).toBeGreaterThan(4);
        const beforeSweep = await boxHashes(page, [...wide, ...straight]);
        await page.getByRole('checkbox', { name: 'Tension sweep', exact: true }).check();
        await run(page, 50, 25);
        const afterSweep = await boxHashes(page, [...wide, ...straight]);
        expect(afterSweep.filter((h, k) => h !== beforeSweep[k]).length).toBe(wide.length + straight.length);
        const sweepLegend = page.getByRole('list', { name: /Tension sweep/ });
        const sweepItems = await sweepLegend.getByRole('listitem').allTextContents();
        expect(sweepItems.map((t) => parseFloat(t.replace(/^.*τ = /, '')))).toEqual([...TENSION_SWEEP]);
        const colours = await sweepLegend
          .getByRole('listitem')
          .locator('span[aria-hidden]')
          .evaluateAll((es) => es.map((e) => getComputedStyle(e).borderTopColor));
        expect(new Set(colours).size).toBe(TENSION_SWEEP.length);
        const last = colours[colours.length - 1]!.match(/\d+/g)!.slice(0, 3).map(Number);
        const sweepNear = await colourNear(page, wide, last, 45);
        expect(sweepNear.filter(Boolean).length).toBeGreaterThanOrEqual(wide.length - 1);
        await screenshot(page, 'compare-sweep');
        expect(errors).toEqual([]);
      });
    },
  );

  it(
    'Uniform-u car moves by equal steps of u at the target average speed, drawn and plotted',
    { timeout: 120_000 },
    async () => {
      await withApp(openAppWithClock(), async ({ page, errors }) => {
        const uneven = [
          { x: 80, y: 380 },
          { x: 130, y: 330 },
          { x: 520, y: 420 },
          { x: 570, y: 330 },
          { x: 900, y: 380 },
        ];
        await loadPath(page, uneven, { grain: 32, loop: 'once', speed: 900 });
        await page.getByRole('button', { name: 'Restart', exact: true }).click();
        await setPlaying(page, false);
        const plot = page.getByRole('img', { name: 'Distance–time and speed–time plots' });
        const plotPixels = (): Promise<string> => plot.evaluate((c) => (c as HTMLCanvasElement).toDataURL());
        const plotBefore = await plotPixels();
        await page.getByRole('checkbox', { name: 'Uniform-u car', exact: true }).check();
        await run(page, 50, 25);
        await setPlaying(page, true);
        const samples: { t: number; u: number; d: number; exact: number }[] = [];
        for (let k = 0; k < 8; k++) {
          await run(page, 100, 100);
          samples.push(
            await page.evaluate(() => {
              const h = window.__pathlab!;
              const c = h.compareAnimation;
              return {
                t: c.clock.timeFraction,
                u: c.where.segment + c.where.u,
                d: c.position.distance,
                exact: h.animation.position.distance,
              };
            }),
          );
        }
        const segments = uneven.length - 1;
        // Equal steps of u: u = segments · time fraction at every frame, while the distance does not follow it.
        for (const s of samples) expect(Math.abs(s.u - segments * s.t)).toBeLessThan(1e-9);
        const length = await readout(page, 'Path length');
        expect(samples.some((s) => Math.abs(s.d - s.exact) > 20)).toBe(true);
        // Same average speed: the same clock as the exact car, whose lap is length / target speed.
        const duration = await page.evaluate(() => window.__pathlab!.compareAnimation.clock.duration);
        expect(Math.abs(duration - (length / 900) * 1000)).toBeLessThan(1e-6 * duration);
        expect(await page.evaluate(() => window.__pathlab!.animation.clock.timeFraction)).toBe(samples[7]!.t);
        // Drawn: with the car on, the canvas under the uniform-u car differs from the same frame without it.
        const where = await page.evaluate(() => {
          const h = window.__pathlab!;
          const p = h.compareAnimation.pose;
          const v = h.state.view;
          return { x: p.x * v.scale + v.offsetX, y: p.y * v.scale + v.offsetY };
        });
        await setPlaying(page, false);
        await run(page, 50, 25);
        const withCar = await boxHashes(page, [where]);
        await screenshot(page, 'compare-uniform-car');
        // Plotted: the v(t) plot carries a second curve and names it.
        expect(await plotPixels()).not.toBe(plotBefore);
        expect(await page.locator('.pl-plots p').textContent()).toMatch(/uniform-u car/);
        await page.getByRole('checkbox', { name: 'Uniform-u car', exact: true }).uncheck();
        await run(page, 50, 25);
        expect(await boxHashes(page, [where])).not.toEqual(withCar);
        expect(await page.locator('.pl-plots p').textContent()).not.toMatch(/uniform-u car/);
        // Run to the end of the lap: the uniform-u car arrives with the exact car.
        await page.getByRole('checkbox', { name: 'Uniform-u car', exact: true }).check();
        await setPlaying(page, true);
        await run(page, duration + 100, 500);
        const end = await page.evaluate(() => {
          const h = window.__pathlab!;
          return { d: h.compareAnimation.position.distance, exact: h.animation.position.distance };
        });
        expect(Math.abs(end.d - length)).toBeLessThan(0.01);
        expect(Math.abs(end.exact - length)).toBeLessThan(0.01);
        expect(errors).toEqual([]);
      });
    },
  );

  it('Compare arc-length methods fills the table; the chords row follows the grain', { timeout: 120_000 }, async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      await loadPath(page, WAVE, { grain: 8 });
      await setPlaying(page, false);
      const button = page.getByRole('button', { name: 'Compare arc-length methods', exact: true });
      await button.click();
      const table = page.getByRole('table', { name: 'Arc-length methods', exact: true });
      await table.waitFor();
      const read = async (): Promise<{ name: string; length: number; error: number }[]> =>
        table.locator('tbody tr').evaluateAll((rows) =>
          rows.map((r) => {
            const tds = r.querySelectorAll('td');
            return {
              name: r.querySelector('th')!.textContent,
              length: parseFloat(tds[0]!.textContent),
              error: parseFloat(tds[1]!.textContent),
            };
          }),
        );
      const coarse = await read();
      expect(coarse.map((r) => r.name)).toEqual([
        'Gauss–Legendre',
        'Simpson',
        'Chords over the drawn samples (grain 8)',
        '200 chords (three.js default)',
      ]);
      const length = await readout(page, 'Path length');
      // Gauss is the app's own method: its length is the readout, to the readout's 0.001 px.
      expect(Math.abs(coarse[0]!.length - length)).toBeLessThanOrEqual(0.0005 + 1e-9);
      expect(coarse[0]!.error).toBeLessThan(1e-9);
      expect(coarse[1]!.error).toBeLessThan(1e-9);
      for (const r of coarse.slice(2)) expect(r.length).toBeLessThan(length);
      await page.getByRole('spinbutton', { name: 'Grain', exact: true }).fill('64');
      await page.getByRole('spinbutton', { name: 'Grain', exact: true }).press('Enter');
      await page.getByRole('status').filter({ hasText: 'press' }).waitFor();
      await button.click();
      const fine = await read();
      expect(fine[2]!.name).toBe('Chords over the drawn samples (grain 64)');
      expect(fine[2]!.length).not.toBe(coarse[2]!.length);
      expect(fine[2]!.error).toBeLessThan(coarse[2]!.error);
      // The exact rows and three.js's whole-curve chords do not depend on the grain.
      expect(fine[0]!.length).toBe(coarse[0]!.length);
      expect(fine[3]!.length).toBe(coarse[3]!.length);
      await table.scrollIntoViewIfNeeded();
      await screenshot(page, 'compare-methods');
      expect(errors).toEqual([]);
    });
  });
});
