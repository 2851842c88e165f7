// Quiet when idle, and accessible: axe-core finds no violation on the empty page, with a path, playing, with
// the help open, with the math view, the comparisons, Recent and lecture mode open, and on a phone; the header mascot drives only while hovered or while the car plays; an idle
// page requests no frames.
import { createRequire } from 'node:module';
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import type {} from '../../src/testHook';
import { closeBrowser, openApp, openAppIn, screenshot, withApp } from './harness';

afterAll(closeBrowser);

const AXE = createRequire(import.meta.url).resolve('axe-core/axe.min.js');

/** The app in a context that lets the test inject axe-core past the page's Content-Security-Policy. */
const openForAxe = (width: number, height: number) =>
  openAppIn({ viewport: { width, height }, deviceScaleFactor: 1, reducedMotion: 'no-preference', bypassCSP: true });

/** axe-core's violations on the page as it is now, each as "rule: selector, …". */
async function violations(page: Page): Promise<string[]> {
  if (!(await page.evaluate(() => 'axe' in window))) await page.addScriptTag({ path: AXE });
  return page.evaluate(async () => {
    const axe = (
      window as unknown as {
        axe: { run(ctx: Document): Promise<{ violations: { id: string; nodes: { target: string[] }[] }[] }> };
      }
    ).axe;
    const result = await axe.run(document);
    return result.violations.map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
  });
}

const running = (page: Page, selector: string) =>
  page.locator(selector).evaluate((e) => e.getAnimations().filter((a) => a.playState === 'running').length);

describe('accessibility and an idle page', () => {
  it('axe-core: no violation on the empty page, with a path, playing, and with the help open', async () => {
    await withApp(openForAxe(1400, 900), async ({ page, errors }) => {
      expect(await violations(page), 'empty page').toEqual([]);
      await page.getByRole('combobox', { name: 'Example', exact: true }).selectOption('bezier-s');
      expect(await violations(page), 'with a path').toEqual([]);
      await page.getByRole('button', { name: 'Play', exact: true }).click();
      await page.getByRole('button', { name: 'Pause', exact: true }).waitFor();
      expect(await violations(page), 'playing').toEqual([]);
      await page.getByRole('button', { name: 'Help', exact: true }).click();
      await page.getByRole('dialog', { name: 'Help' }).waitFor();
      expect(await violations(page), 'help open').toEqual([]);
      expect(errors).toEqual([]);
    });
  });

  it('axe-core: no violation with the math view, the comparisons, Recent and lecture mode open', async () => {
    await withApp(openForAxe(1400, 900), async ({ page, errors }) => {
      await page.getByRole('combobox', { name: 'Example', exact: true }).selectOption('race-track');
      await page.getByRole('checkbox', { name: 'Show math', exact: true }).check();
      await page.getByRole('region', { name: 'Math', exact: true }).waitFor();
      await page.getByRole('img', { name: 'Basis functions', exact: true }).waitFor();
      expect(await violations(page), 'math view open').toEqual([]);
      for (const name of ['Ghost curves', 'Tension sweep', 'Uniform-u car', 'Curvature comb']) {
        await page.getByRole('checkbox', { name, exact: true }).check();
      }
      await page.getByRole('button', { name: 'Compare arc-length methods', exact: true }).click();
      await page.getByRole('table', { name: 'Arc-length methods', exact: true }).locator('td').first().waitFor();
      expect(await violations(page), 'comparisons on').toEqual([]);
      await page.getByRole('button', { name: 'Recent', exact: true }).click();
      await page.getByRole('dialog', { name: 'Recent versions' }).waitFor();
      expect(await violations(page), 'Recent open').toEqual([]);
      await page.keyboard.press('Escape');
      await page.getByRole('dialog', { name: 'Recent versions' }).waitFor({ state: 'hidden' });
      await page.getByRole('button', { name: 'Lecture mode', exact: true }).click();
      await expect
        .poll(() => page.getByRole('button', { name: 'Lecture mode' }).getAttribute('aria-pressed'))
        .toBe('true');
      expect(await violations(page), 'lecture mode').toEqual([]);
      expect(errors).toEqual([]);
    });
  });

  it('axe-core: no violation on a phone (390 × 844), empty and with a path', async () => {
    await withApp(openForAxe(390, 844), async ({ page, errors }) => {
      expect(await violations(page), 'empty page').toEqual([]);
      await screenshot(page, 'phone-empty');
      await page.getByRole('combobox', { name: 'Example', exact: true }).selectOption('race-track');
      expect(await violations(page), 'with a path').toEqual([]);
      expect(errors).toEqual([]);
    });
  });

  it('the mascot rests on an idle page; it drives while hovered and while the car plays', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      await page.mouse.move(5, 5);
      expect(await page.evaluate(() => document.getAnimations().filter((a) => a.playState === 'running').length)).toBe(
        0,
      );

      await page.locator('.pl-mascot').hover();
      expect(await running(page, '.pl-mascot-car')).toBe(1);
      await page.mouse.move(5, 5);
      expect(await running(page, '.pl-mascot-car')).toBe(0);

      await page.getByRole('combobox', { name: 'Example', exact: true }).selectOption('tension');
      await page.getByRole('button', { name: 'Play', exact: true }).click();
      await page.getByRole('button', { name: 'Pause', exact: true }).waitFor();
      expect(await running(page, '.pl-mascot-car')).toBe(1);
      await page.getByRole('button', { name: 'Pause', exact: true }).click();
      expect(await running(page, '.pl-mascot-car')).toBe(0);
      expect(errors).toEqual([]);
    });
  });

  it('an idle page draws no frames, with or without a path (a reload restores it paused)', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      const frames = () => page.evaluate(() => window.__pathlab!.frameTimes.length);
      await page.waitForTimeout(300);
      const before = await frames();
      await page.waitForTimeout(600);
      expect(await frames()).toBe(before);

      await page.getByRole('combobox', { name: 'Example', exact: true }).selectOption('figure-eight');
      await page.waitForTimeout(300);
      const loaded = await frames();
      await page.waitForTimeout(600);
      expect(await frames()).toBe(loaded);
      expect(await page.evaluate(() => window.__pathlab!.animation.clock.playing)).toBe(false);
      expect(errors).toEqual([]);
    });
  });
});
