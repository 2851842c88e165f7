import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { loadPath, readoutText, run, setPlaying, WAVE } from './carHelpers';
import { closeBrowser, openApp, prepare, screenshot, withApp, type AppPage, type OpenOptions } from './harness';

afterAll(closeBrowser);

/** The textbook matrices, written out (factors multiplied in), rows u³, u², u, 1. */
const CARDINAL: Record<string, number[]> = {
  '0': [0, 2, -2, 0, 0, -3, 3, 0, 0, 0, 0, 0, 0, 1, 0, 0],
  '0.5': [-0.5, 1.5, -1.5, 0.5, 1, -2.5, 2, -0.5, -0.5, 0, 0.5, 0, 0, 1, 0, 0],
  '1.2': [-1.2, 0.8, -0.8, 1.2, 2.4, -1.8, 0.6, -1.2, -1.2, 0, 1.2, 0, 0, 1, 0, 0],
};
const TEXTBOOK: Record<'blended-parabola' | 'b-spline' | 'bezier', number[]> = {
  'blended-parabola': CARDINAL['0.5']!,
  'b-spline': [-1 / 6, 0.5, -0.5, 1 / 6, 0.5, -1, 0.5, 0, -0.5, 0, 0.5, 0, 1 / 6, 2 / 3, 1 / 6, 0],
  bezier: [-1, 3, -3, 1, 3, -6, 3, 0, -3, 3, 0, 0, 1, 0, 0, 0],
};

/** A wave of seven points: two Bézier pieces with unaligned handles at the anchor P₃. */
const SEVEN = [...WAVE, { x: 1000, y: 300 }, { x: 1100, y: 420 }].map((p) => ({ x: p.x * 0.9, y: p.y }));

/** The text and exact value (data-value) of every td of a table, in order. */
async function cells(page: Page, table: string): Promise<{ text: string; value: number }[]> {
  return page
    .getByRole('table', { name: table, exact: true })
    .locator('td')
    .evaluateAll((tds) =>
      tds.map((td) => ({ text: td.textContent, value: Number((td as HTMLElement).dataset.value) })),
    );
}

/** An output's text and its exact values (data-value, comma-separated). */
async function output(page: Page, name: string): Promise<{ text: string; values: number[] }> {
  return page.getByLabel(name, { exact: true }).evaluate((o) => ({
    text: o.textContent,
    values: ((o as HTMLElement).dataset.value ?? '').split(',').map(Number),
  }));
}

async function showMath(page: Page): Promise<void> {
  await page.getByRole('checkbox', { name: 'Show math', exact: true }).check();
  await page.getByRole('region', { name: 'Math', exact: true }).waitFor();
}

/**
 * Opens the app on a fake clock that moves only when the test runs it, paused a second after the page has
 * loaded (however long the load took on a busy machine).
 */
async function openAppWithClock(options: OpenOptions = {}): Promise<AppPage> {
  return prepare(await openApp({ ...options, clockTime: 1_000_000 }), async (page) => {
    await page.getByLabel('Path editor').waitFor();
    await page.clock.pauseAt((await page.evaluate(() => Date.now())) + 1000);
  });
}

/** Lets the app draw a frame on the fake clock. */
const frame = (page: Page): Promise<void> => page.clock.runFor(50);

describe('the math view', () => {
  it('loads on first use and shows M of every kind at τ = 0, 0.5 and 1.2, live as Tension moves', async () => {
    await withApp(openAppWithClock(), async ({ page, errors }) => {
      const scripts: string[] = [];
      page.on('request', (r) => {
        if (r.resourceType() === 'script') scripts.push(r.url());
      });
      await loadPath(page, WAVE);
      await frame(page);
      expect(await page.getByRole('region', { name: 'Math' }).count()).toBe(0);
      expect(scripts.filter((u) => u.includes('mathView'))).toEqual([]);
      await showMath(page);
      expect(scripts.filter((u) => u.includes('mathView')).length).toBe(1);

      const curve = page.getByRole('combobox', { name: 'Curve', exact: true });
      const check = async (expected: number[], what: string): Promise<void> => {
        await frame(page);
        const m = await cells(page, 'Basis matrix M');
        expect(m.length, what).toBe(16);
        m.forEach((c, i) => {
          expect(Math.abs(c.value - expected[i]!), `${what} M${i} exact`).toBeLessThan(1e-12);
          expect(Math.abs(parseFloat(c.text) - expected[i]!), `${what} M${i} text "${c.text}"`).toBeLessThan(1e-4);
        });
      };
      for (const tension of ['0', '0.5', '1.2']) {
        await page.getByRole('spinbutton', { name: 'Tension', exact: true }).fill(tension);
        await page.getByRole('spinbutton', { name: 'Tension', exact: true }).press('Enter');
        await check(CARDINAL[tension]!, `cardinal τ=${tension}`);
      }
      for (const kind of ['blended-parabola', 'b-spline', 'bezier'] as const) {
        await curve.selectOption(kind);
        for (const tension of [0, 0.5, 1.2]) {
          await loadPath(page, WAVE, { kind, tension });
          await check(TEXTBOOK[kind], `${kind} τ=${tension}`);
        }
      }
      const legend = await page
        .getByRole('img', { name: 'Basis functions', exact: true })
        .getAttribute('aria-describedby');
      expect(await page.locator(`[id="${legend}"]`).textContent()).toContain('sum to 1 for every u');
      expect(errors).toEqual([]);
    });
  });

  it('weights are U·M and P(u) = Σ wᵢBᵢ is where the car is, to 1e-6, playing and paused, for every kind', async () => {
    await withApp(openAppWithClock(), async ({ page, errors }) => {
      await showMath(page);
      for (const [kind, arcLength] of [
        ['cardinal', true],
        ['b-spline', false],
        ['bezier', true],
      ] as const) {
        await loadPath(page, SEVEN, { kind, arcLength, tension: 0.5 });
        await page.getByRole('button', { name: 'Restart', exact: true }).click();
        await setPlaying(page, true);
        for (const [ms, playing] of [
          [500, true],
          [400, false],
        ] as const) {
          await run(page, ms, 250);
          if (!playing) await setPlaying(page, false);
          await frame(page);
          const { car, shown } = await page.evaluate(() => {
            const h = window.__pathlab!;
            const a = h.animation;
            const region = document.querySelector('[aria-labelledby]:has(> h2)')!;
            const byLabel = (name: string): HTMLElement => {
              const label = [...region.querySelectorAll('label')].find((l) => l.textContent === name)!;
              return document.getElementById(label.htmlFor)!;
            };
            const values = (e: HTMLElement): number[] => (e.dataset.value ?? '').split(',').map(Number);
            const table = (caption: string): number[] =>
              Array.from(
                [...region.querySelectorAll('table')]
                  .find((t) => t.caption?.textContent === caption)!
                  .querySelectorAll('td'),
                (td) => Number(td.dataset.value),
              );
            return {
              car: { x: a.pose.x, y: a.pose.y, segment: a.where.segment, u: a.where.u, n: h.model.spline.segmentCount },
              shown: {
                u: values(byLabel('u'))[0]!,
                segment: byLabel('Segment').textContent,
                weights: values(byLabel('Blending weights')),
                point: values(byLabel('P(u)')),
                pointText: byLabel('P(u)').textContent,
                m: table('Basis matrix M'),
                b: table('Control points B'),
              },
            };
          });
          const what = `${kind} ${playing ? 'playing' : 'paused'}`;
          const { u, m, b, weights: w } = shown;
          expect(u, what).toBe(car.u);
          expect(shown.segment, what).toBe(`${car.segment + 1} of ${car.n}`);
          const U = [u ** 3, u ** 2, u, 1];
          for (let c = 0; c < 4; c++) {
            const um = U.reduce((sum, p, r) => sum + p * m[4 * r + c]!, 0);
            expect(Math.abs(w[c]! - um), `${what} w${c}`).toBeLessThan(1e-12);
          }
          const x = w.reduce((sum, wi, i) => sum + wi * b[2 * i]!, 0);
          const y = w.reduce((sum, wi, i) => sum + wi * b[2 * i + 1]!, 0);
          expect(Math.abs(x - car.x), `${what} x`).toBeLessThan(1e-6);
          expect(Math.abs(y - car.y), `${what} y`).toBeLessThan(1e-6);
          expect(shown.pointText).toMatch(/^\(-?\d+\.\d{2}, -?\d+\.\d{2}\)$/);
          expect(Math.abs(shown.point[0]! - car.x)).toBeLessThan(1e-6);
          expect(Math.abs(shown.point[1]! - car.y)).toBeLessThan(1e-6);
        }
      }
      expect(errors).toEqual([]);
    });
  });

  it('reads C² at a B-spline joint, C¹ at a Cardinal one and C⁰ at a Bézier anchor with unaligned handles', async () => {
    await withApp(openAppWithClock({ reducedMotion: 'reduce' }), async ({ page, errors }) => {
      await loadPath(page, SEVEN);
      await showMath(page);
      const joint = page.getByLabel('Joint continuity', { exact: true });
      await frame(page);
      expect(await joint.textContent()).toContain('select a point');
      // Click control point P₃ on the canvas.
      const box = (await page.getByLabel('Path editor').boundingBox())!;
      const at = await page.evaluate(() => {
        const h = window.__pathlab!;
        const p = h.store.doc.points[3]!;
        return {
          x: p.x * h.state.view.scale + h.state.view.offsetX,
          y: p.y * h.state.view.scale + h.state.view.offsetY,
        };
      });
      await page.mouse.click(box.x + at.x, box.y + at.y);
      await frame(page);
      expect(await page.evaluate(() => window.__pathlab!.state.selected)).toBe(3);
      const curve = page.getByRole('combobox', { name: 'Curve', exact: true });
      for (const [kind, expected] of [
        ['b-spline', /^C²/],
        ['cardinal', /^C¹/],
        ['blended-parabola', /^C¹/],
        ['bezier', /^C⁰/],
      ] as const) {
        await curve.selectOption(kind);
        await frame(page);
        expect(await joint.textContent(), kind).toMatch(expected);
      }
      expect(errors).toEqual([]);
    });
  });

  it('while paused, hovering along the curve scrubs u; the comb, the overlay and the plot draw', async () => {
    await withApp(openAppWithClock({ reducedMotion: 'reduce' }), async ({ page, errors }) => {
      await loadPath(page, SEVEN, { kind: 'cardinal', tension: 0.5 });
      await page.getByRole('button', { name: 'Fit', exact: true }).click();
      await frame(page);
      const before = await canvasInk(page);
      await showMath(page);
      await frame(page);
      const box = (await page.getByLabel('Path editor').boundingBox())!;
      // The point at u = 0.3 of segment 3, on screen.
      const target = await page.evaluate(() => {
        const h = window.__pathlab!;
        const p = h.model.spline.point(2, 0.3);
        const v = h.state.view;
        return { x: p.x * v.scale + v.offsetX, y: p.y * v.scale + v.offsetY, px: p.x, py: p.y };
      });
      await page.mouse.move(box.x + target.x, box.y + target.y);
      await frame(page);
      expect((await output(page, 'Segment')).text).toBe('3 of 6');
      expect(Math.abs((await output(page, 'u')).values[0]! - 0.3)).toBeLessThan(0.01);
      const p = (await output(page, 'P(u)')).values;
      expect(Math.hypot(p[0]! - target.px, p[1]! - target.py)).toBeLessThan(1.5);
      // The segment highlight, the window and P(u) add ink to the canvas; the comb adds more.
      const marked = await canvasInk(page);
      expect(marked).toBeGreaterThan(before + 500);
      await page.getByRole('checkbox', { name: 'Curvature comb', exact: true }).check();
      await frame(page);
      expect(await canvasInk(page)).toBeGreaterThan(marked + 500);
      // The slider scrubs the same segment.
      await page.getByRole('slider', { name: 'Scrub u', exact: true }).fill('0.75');
      await frame(page);
      expect((await output(page, 'u')).values[0]).toBe(0.75);
      expect((await output(page, 'Segment')).text).toBe('3 of 6');
      const plotInk = await page.getByRole('img', { name: 'Basis functions', exact: true }).evaluate((c) => {
        const canvas = c as HTMLCanvasElement;
        const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
        let ink = 0;
        for (let i = 3; i < data.length; i += 4) if (data[i]! > 0) ink++;
        return ink;
      });
      expect(plotInk).toBeGreaterThan(1000);
      await page.getByRole('region', { name: 'Math', exact: true }).scrollIntoViewIfNeeded();
      await screenshot(page, 'math-view');
      expect(errors).toEqual([]);
    });
  });

  it('in lecture mode the math view stays in the strip and hovering scrubs where the pointer is', async () => {
    await withApp(openAppWithClock({ viewport: { width: 1920, height: 1080 } }), async ({ page, errors }) => {
      await loadPath(page, SEVEN, { kind: 'cardinal', tension: 0.5 });
      await showMath(page);
      await page.getByRole('button', { name: 'Lecture mode', exact: true }).click();
      // Lecture mode fits the path to the full-screen canvas on the next frame.
      await frame(page);
      await frame(page);
      // The figures that follow the car are on screen, in the strip below the canvas.
      const canvasBox = (await page.getByLabel('Path editor').boundingBox())!;
      for (const name of ['Segment', 'u', 'P(u)']) {
        const box = (await page.getByLabel(name, { exact: true }).boundingBox())!;
        expect(box.y, name).toBeGreaterThanOrEqual(canvasBox.y + canvasBox.height - 1);
        expect(box.y + box.height, name).toBeLessThanOrEqual(1080);
      }
      // The canvas draws at twice the size: a world point is at 2 × its drawing position on screen.
      const target = await page.evaluate(() => {
        const h = window.__pathlab!;
        const p = h.model.spline.point(2, 0.3);
        const v = h.state.view;
        return { x: p.x * v.scale + v.offsetX, y: p.y * v.scale + v.offsetY, px: p.x, py: p.y };
      });
      await page.mouse.move(canvasBox.x + 2 * target.x, canvasBox.y + 2 * target.y);
      await frame(page);
      expect((await output(page, 'Segment')).text).toBe('3 of 6');
      const p = (await output(page, 'P(u)')).values;
      expect(Math.hypot(p[0]! - target.px, p[1]! - target.py)).toBeLessThan(1.5);
      await screenshot(page, 'math-view-lecture');
      expect(errors).toEqual([]);
    });
  });

  it('the Heading readout states its convention: math (counter-clockwise, y up) by default, screen on request', async () => {
    await withApp(openAppWithClock(), async ({ page, errors }) => {
      // Straight down the screen.
      await loadPath(
        page,
        [
          { x: 300, y: 100 },
          { x: 300, y: 300 },
          { x: 300, y: 500 },
        ],
        { loop: 'once' },
      );
      await page.getByRole('button', { name: 'Restart', exact: true }).click();
      await setPlaying(page, true);
      await run(page, 600, 100);
      const heading = page.getByLabel('Heading', { exact: true });
      const statement = async (): Promise<string> => {
        const id = (await heading.getAttribute('aria-describedby'))!;
        return (await page.locator(`[id="${id}"]`).textContent()) ?? '';
      };
      expect(parseFloat(await readoutText(page, 'Heading'))).toBe(-90);
      expect(await statement()).toContain('counter-clockwise from +x, y up');
      const convention = page.getByRole('combobox', { name: 'Heading convention', exact: true });
      await convention.selectOption('screen');
      await run(page, 100, 50);
      expect(parseFloat(await readoutText(page, 'Heading'))).toBe(90);
      expect(await statement()).toContain('clockwise from +x, y down');
      expect(await page.evaluate(() => window.__pathlab!.store.doc.settings.headingConvention)).toBe('screen');
      expect(errors).toEqual([]);
    });
  });
});

/** Pixels of the path canvas that are not white. */
async function canvasInk(page: Page): Promise<number> {
  return page.getByLabel('Path editor').evaluate((c) => {
    const canvas = c as HTMLCanvasElement;
    const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
    let ink = 0;
    for (let i = 0; i < data.length; i += 4) if (data[i]! < 250 || data[i + 1]! < 250 || data[i + 2]! < 250) ink++;
    return ink;
  });
}
