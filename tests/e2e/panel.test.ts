import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { closeBrowser, openApp, withApp } from './harness';
import type {} from '../../src/testHook';

afterAll(closeBrowser);

const exact = { exact: true } as const;

function number(page: Page, name: string) {
  return page.getByRole('spinbutton', { name, exact: true });
}

/** Clicks five points on the canvas (the editor adds one per click on empty canvas). */
async function drawPath(page: Page): Promise<void> {
  const c = (await page.getByLabel('Path editor').boundingBox())!;
  for (const [x, y] of [
    [120, 300],
    [260, 180],
    [400, 360],
    [540, 200],
    [680, 320],
  ] as const) {
    await page.mouse.click(c.x + x, c.y + y);
  }
  // The clicks reach the editor once its pointer code has loaded; the readouts follow on the next frame.
  await page.waitForFunction(() => window.__pathlab!.store.doc.points.length === 5);
  await expect.poll(() => pathLength(page)).toBeGreaterThan(0);
}

async function pathLength(page: Page): Promise<number> {
  return parseFloat((await page.getByLabel('Path length', { exact: true }).textContent()) ?? '');
}

async function alertText(page: Page): Promise<string> {
  return ((await page.getByRole('alert').textContent()) ?? '').trim();
}

describe('the control panel', () => {
  it('offers every control, button and readout of the UI contract under its accessible name', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      const curve = page.getByRole('combobox', { name: 'Curve', exact: true });
      const values = await curve.locator('option').evaluateAll((os) => os.map((o) => (o as HTMLOptionElement).value));
      expect(values).toEqual([
        'cardinal',
        'blended-parabola',
        'b-spline',
        'bezier',
        'catmull-rom',
        'kochanek-bartels',
        'natural',
      ]);

      for (const name of ['Tension', 'Grain', 'Density', 'Target speed']) {
        const input = page.getByLabel(name, exact);
        expect(await input.evaluate((e) => (e as HTMLInputElement).type)).toBe('number');
        await expect(number(page, name).count()).resolves.toBe(1);
        await expect(page.getByRole('slider', { name: `${name} slider`, exact: true }).count()).resolves.toBe(1);
      }
      for (const name of ['Ends', 'Motion', 'Loop', 'Sprite', 'Arc-length method']) {
        await expect(page.getByRole('combobox', { name, exact: true }).count()).resolves.toBe(1);
      }
      for (const name of [
        'Closed',
        'Arc-length parameterisation',
        'Show control polygon',
        'Show markers',
        'Show curve',
      ]) {
        await expect(page.getByRole('checkbox', { name, exact: true }).count()).resolves.toBe(1);
      }
      for (const name of ['Play', 'Restart', 'Clear', 'Undo', 'Redo', 'Fit']) {
        await expect(page.getByRole('button', { name, exact: true }).count()).resolves.toBe(1);
      }
      const readouts = [
        'Path length',
        'Samples',
        'Interpolation time',
        'Parameterisation time',
        'Distance',
        'Speed',
        'Heading',
      ];
      for (const name of readouts) {
        const out = page.getByLabel(name, exact);
        expect(await out.evaluate((e) => e.tagName)).toBe('OUTPUT');
        expect(await out.textContent()).toMatch(/^-?\d/);
      }
      await expect(page.getByRole('alert').count()).resolves.toBe(1);
      await expect(page.getByRole('group', { name: 'Readouts' }).count()).resolves.toBe(1);
      expect(await page.getByText('About the curves').count()).toBe(1);
      expect(errors).toEqual([]);
    });
  });

  it('applies a Tension slider drag live, as one undo step that Undo and Redo restore', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      const tension = number(page, 'Tension');
      const slider = page.getByRole('slider', { name: 'Tension slider' });
      const undo = page.getByRole('button', { name: 'Undo', exact: true });
      const redo = page.getByRole('button', { name: 'Redo', exact: true });
      await drawPath(page);
      const length0 = await pathLength(page);
      expect(length0).toBeGreaterThan(0);
      expect(await tension.inputValue()).toBe('0.5');

      const box = (await slider.boundingBox())!;
      const x0 = box.x + box.width * 0.25; // τ = 0.5 of 0…2
      const y = box.y + box.height / 2;
      await page.mouse.move(x0, y);
      await page.mouse.down();
      await page.mouse.move(x0 + box.width * 0.1, y, { steps: 4 });
      // Mid-drag: the number field mirrors the slider and the document (hence the curve's length) has changed.
      const mid = Number(await tension.inputValue());
      expect(mid).toBeGreaterThan(0.5);
      expect(await pathLength(page)).not.toBe(length0);
      await page.mouse.move(x0 + box.width * 0.3, y, { steps: 6 });
      await page.mouse.up();
      const end = Number(await tension.inputValue());
      expect(end).toBeGreaterThan(mid);
      expect(Number(await slider.inputValue())).toBe(end);

      const lengthEnd = await pathLength(page);

      await undo.click();
      expect(await tension.inputValue()).toBe('0.5');
      expect(Number(await slider.inputValue())).toBe(0.5);
      expect(await pathLength(page)).toBe(length0);
      // The whole drag was one step: the next undo removes the last point, not a smaller tension step.
      await undo.click();
      expect(await tension.inputValue()).toBe('0.5');
      await redo.click();
      await redo.click();
      expect(Number(await tension.inputValue())).toBe(end);
      expect(await pathLength(page)).toBe(lengthEnd);
      expect(await redo.isDisabled()).toBe(true);
      expect(errors).toEqual([]);
    });
  });

  it('rejects a bad value with an alert naming the field and its range, and leaves the document unchanged', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      const tension = number(page, 'Tension');
      const undo = page.getByRole('button', { name: 'Undo', exact: true });
      await drawPath(page);
      const before = await pathLength(page);
      expect(before).toBeGreaterThan(0);

      await tension.fill('5');
      await tension.press('Enter');
      expect(await alertText(page)).toBe('Tension must be a number from 0 to 2 (got 5).');
      expect(await tension.getAttribute('aria-invalid')).toBe('true');
      expect(await pathLength(page)).toBe(before); // the curve kept τ = 0.5

      await tension.fill('');
      await tension.press('Enter');
      expect(await alertText(page)).toBe('Tension is empty: enter a number from 0 to 2.');
      expect(await pathLength(page)).toBe(before);

      await tension.fill('1');
      await tension.press('Enter');
      expect(await alertText(page)).toBe('');
      expect(await tension.getAttribute('aria-invalid')).toBeNull();
      expect(await pathLength(page)).not.toBe(before);
      // One undo step for τ = 1: the bad values in between were never committed.
      await undo.click();
      expect(await tension.inputValue()).toBe('0.5');
      expect(await pathLength(page)).toBe(before);
      await page.getByRole('button', { name: 'Redo', exact: true }).click();
      expect(await tension.inputValue()).toBe('1');

      await number(page, 'Grain').fill('2.5');
      await number(page, 'Grain').press('Enter');
      expect(await alertText(page)).toBe('Grain must be a whole number from 1 to 256 (got 2.5).');
      await number(page, 'Grain').fill('300');
      await number(page, 'Grain').press('Enter');
      expect(await alertText(page)).toBe('Grain must be a whole number from 1 to 256 (got 300).');
      await number(page, 'Target speed').fill('0');
      await number(page, 'Target speed').press('Enter');
      expect(await alertText(page)).toBe('Target speed must be a number from 1 to 5000 px/s (got 0).');
      // Undo rewrites every field from the document, which clears their errors.
      await undo.click();
      expect(await tension.inputValue()).toBe('0.5');
      expect(await pathLength(page)).toBe(before);
      expect(await number(page, 'Grain').inputValue()).toBe('16');
      expect(await number(page, 'Target speed').inputValue()).toBe('200');
      expect(await alertText(page)).toBe('');
      expect(await page.locator('[aria-invalid="true"]').count()).toBe(0);
      expect(errors).toEqual([]);
    });
  });

  it('checks k1 ≤ k2 for sine pieces and commits the pair only when it is in order', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      const motion = page.getByRole('combobox', { name: 'Motion', exact: true });
      const undo = page.getByRole('button', { name: 'Undo', exact: true });
      expect(await number(page, 'k1').count()).toBe(0); // hidden while uniform
      await motion.selectOption('sine-pieces');
      const k1 = number(page, 'k1');
      const k2 = number(page, 'k2');
      expect(await k1.inputValue()).toBe('0.25');
      expect(await k2.inputValue()).toBe('0.75');

      await k1.fill('0.9');
      await k1.press('Enter');
      expect(await alertText(page)).toBe('k1 must not be greater than k2: choose k1 ≤ k2 (now 0.9 > 0.75).');
      expect(await k1.getAttribute('aria-invalid')).toBe('true');
      await k2.fill('0.95');
      // Leaving k1 put the document's 0.25 back in it.
      expect(await k1.inputValue()).toBe('0.25');
      await k2.press('Enter');
      expect(await alertText(page)).toBe('');
      expect(await k1.getAttribute('aria-invalid')).toBeNull();
      // In order now: k2 first, then k1.
      await k1.fill('0.9');
      await k1.press('Enter');
      expect(await alertText(page)).toBe('');
      expect(await page.evaluate(() => window.__pathlab!.store.doc.settings.profile)).toEqual({
        kind: 'sine-pieces',
        k1: 0.9,
        k2: 0.95,
      });

      // Three steps: the profile choice, (0.25, 0.95), then (0.9, 0.95). The bad k1 alone was never committed.
      await undo.click();
      expect(await k1.inputValue()).toBe('0.25');
      expect(await k2.inputValue()).toBe('0.95');
      await undo.click();
      expect(await k1.inputValue()).toBe('0.25');
      expect(await k2.inputValue()).toBe('0.75');
      await undo.click();
      expect(await motion.inputValue()).toBe('uniform');
      expect(await undo.isDisabled()).toBe(true);
      expect(errors).toEqual([]);
    });
  });

  it('restores curve settings with Undo and Redo, and disables Tension and Ends where they do not apply', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      const curve = page.getByRole('combobox', { name: 'Curve', exact: true });
      const ends = page.getByRole('combobox', { name: 'Ends', exact: true });
      const closed = page.getByRole('checkbox', { name: 'Closed', exact: true });
      const tension = number(page, 'Tension');
      const undo = page.getByRole('button', { name: 'Undo', exact: true });
      const redo = page.getByRole('button', { name: 'Redo', exact: true });

      await curve.selectOption('bezier');
      expect(await tension.isDisabled()).toBe(true);
      expect(await ends.isDisabled()).toBe(true);
      await curve.selectOption('b-spline');
      expect(await tension.isDisabled()).toBe(true);
      expect(await ends.isEnabled()).toBe(true);
      await ends.selectOption('duplicate');
      await closed.check();
      expect(await ends.isDisabled()).toBe(true);
      await number(page, 'Density').fill('9');
      await number(page, 'Density').press('Enter');
      await page.getByRole('checkbox', { name: 'Show markers', exact: true }).uncheck();

      for (let i = 0; i < 6; i += 1) await undo.click();
      expect(await curve.inputValue()).toBe('cardinal');
      expect(await ends.inputValue()).toBe('reflect');
      expect(await closed.isChecked()).toBe(false);
      expect(await number(page, 'Density').inputValue()).toBe('4');
      expect(await page.getByRole('checkbox', { name: 'Show markers', exact: true }).isChecked()).toBe(true);
      expect(await tension.isEnabled()).toBe(true);
      expect(await undo.isDisabled()).toBe(true);

      for (let i = 0; i < 6; i += 1) await redo.click();
      expect(await curve.inputValue()).toBe('b-spline');
      expect(await ends.inputValue()).toBe('duplicate');
      expect(await closed.isChecked()).toBe(true);
      expect(await number(page, 'Density').inputValue()).toBe('9');
      expect(await page.getByRole('checkbox', { name: 'Show markers', exact: true }).isChecked()).toBe(false);
      expect(errors).toEqual([]);
    });
  });

  it('clears the path as one undoable step, disables Play on the empty path with a hint, and names the play button Pause while playing', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      await drawPath(page);
      const length = await pathLength(page);
      expect(length).toBeGreaterThan(0);
      await page.getByRole('button', { name: 'Clear', exact: true }).click();
      expect(await pathLength(page)).toBe(0);
      await page.getByRole('button', { name: 'Undo', exact: true }).click();
      expect(await pathLength(page)).toBe(length);
      await page.getByRole('button', { name: 'Redo', exact: true }).click();
      expect(await pathLength(page)).toBe(0);

      // Nothing to drive on: Play is disabled, and the hint it is described by says what to do.
      const play = page.getByRole('button', { name: 'Play', exact: true });
      expect(await play.isDisabled()).toBe(true);
      const hint = await play.evaluate((b) => {
        const ids = (b.getAttribute('aria-describedby') ?? '').split(' ');
        const el = ids.map((id) => document.getElementById(id)).find((e) => e !== null);
        return el && !el.hidden ? el.textContent : null;
      });
      expect(hint).toBe('Add two points on the canvas, or pick an example, to play.');
      await page.getByRole('button', { name: 'Undo', exact: true }).click();
      expect(await play.isEnabled()).toBe(true);

      await page.getByRole('button', { name: 'Play', exact: true }).click();
      expect(await page.getByRole('button', { name: 'Pause', exact: true }).count()).toBe(1);
      expect(await page.getByRole('button', { name: 'Play', exact: true }).count()).toBe(0);
      await page.getByRole('button', { name: 'Pause', exact: true }).click();
      expect(await page.getByRole('button', { name: 'Play', exact: true }).count()).toBe(1);
      expect(errors).toEqual([]);
    });
  });

  it('can be operated from the keyboard: Tab reaches the controls, arrows move a slider, Enter presses Undo', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      await page.getByRole('combobox', { name: 'Curve', exact: true }).focus();
      const reached = new Set<string>();
      for (let i = 0; i < 40; i += 1) {
        const name = await page.evaluate(() => {
          const a = document.activeElement as HTMLElement | null;
          if (!a) return '';
          const byLabel = a.id ? document.querySelector(`label[for="${a.id}"]`)?.textContent : undefined;
          return (a.getAttribute('aria-label') ?? byLabel ?? a.textContent).trim();
        });
        reached.add(name);
        await page.keyboard.press('Tab');
      }
      for (const name of [
        'Curve',
        'Tension',
        'Tension slider',
        'Ends',
        'Closed',
        'Grain',
        'Density',
        'Show curve',
        'Arc-length parameterisation',
        'Arc-length method',
        'Target speed',
        'Motion',
        'Loop',
        'Sprite',
      ]) {
        expect(reached, name).toContain(name);
      }

      const slider = page.getByRole('slider', { name: 'Tension slider' });
      await slider.focus();
      await page.keyboard.press('ArrowRight');
      await page.keyboard.press('ArrowRight');
      expect(await number(page, 'Tension').inputValue()).toBe('0.6');
      await page.getByRole('button', { name: 'Undo', exact: true }).focus();
      await page.keyboard.press('Enter');
      // A run of key presses on one slider is one undo step (leaving the slider ends the run).
      expect(await number(page, 'Tension').inputValue()).toBe('0.5');
      expect(errors).toEqual([]);
    });
  });

  it('undoes a setting with Ctrl+Z while its checkbox or select keeps the focus, which keeps its own arrows and Delete', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      await drawPath(page);
      const points = () => page.evaluate(() => JSON.stringify(window.__pathlab!.store.doc.points));
      // Select the last point: arrows and Delete would otherwise have nothing to act on.
      const c = (await page.getByLabel('Path editor').boundingBox())!;
      await page.mouse.click(c.x + 680, c.y + 320);
      expect(await page.evaluate(() => window.__pathlab!.state.selected)).toBe(4);
      const before = await points();

      const closed = page.getByRole('checkbox', { name: 'Closed', exact: true });
      await closed.focus();
      await page.keyboard.press('Space');
      expect(await closed.isChecked()).toBe(true);
      await page.keyboard.press('Control+z');
      expect(await closed.isChecked()).toBe(false);
      await page.keyboard.press('Control+Shift+z');
      expect(await closed.isChecked()).toBe(true);
      // Arrows and Delete on the focused checkbox are the checkbox's, not the selected point's.
      for (const key of ['ArrowLeft', 'ArrowDown', 'Delete', 'Backspace']) await page.keyboard.press(key);
      expect(await points()).toBe(before);

      const curve = page.getByRole('combobox', { name: 'Curve', exact: true });
      await curve.focus();
      await curve.selectOption('b-spline');
      expect(await curve.evaluate((e) => e === document.activeElement)).toBe(true);
      await page.keyboard.press('Control+z');
      expect(await curve.inputValue()).toBe('cardinal');
      // Arrows on the focused select are the select's: no point moves.
      await page.keyboard.press('ArrowLeft');
      await page.keyboard.press('ArrowUp');
      expect(await points()).toBe(before);

      // A text-like field keeps its own undo: Ctrl+Z there leaves the document's history alone.
      await number(page, 'Tension').focus();
      await page.keyboard.press('Control+z');
      expect(await closed.isChecked()).toBe(true);
      expect(errors).toEqual([]);
    });
  });

  it('rewrites a readout only when its text changes', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      await drawPath(page);
      await page.getByLabel('Path length', exact).evaluate((out) => {
        const w = window as unknown as { readoutWrites: number };
        w.readoutWrites = 0;
        new MutationObserver((records) => {
          w.readoutWrites += records.length;
        }).observe(out, { childList: true, characterData: true, subtree: true });
      });
      const writes = () => page.evaluate(() => (window as unknown as { readoutWrites: number }).readoutWrites);
      // Settings that leave the curve alone push the readouts again with the same length.
      await page.getByRole('checkbox', { name: 'Show markers', exact: true }).uncheck();
      await page.getByRole('checkbox', { name: 'Show control polygon', exact: true }).uncheck();
      await page.getByRole('checkbox', { name: 'Show markers', exact: true }).check();
      expect(await writes()).toBe(0);
      await number(page, 'Tension').fill('1');
      await number(page, 'Tension').press('Enter');
      expect(await writes()).toBeGreaterThan(0);
      expect(errors).toEqual([]);
    });
  });

  it('shows app messages in the alert, which the user can dismiss', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      // Trigger a field error, then dismiss it: the alert empties, and the field, left, shows the document's value.
      await number(page, 'Density').fill('65');
      await number(page, 'Density').press('Enter');
      expect(await alertText(page)).toBe('Density must be a whole number from 0 to 64 (got 65).');
      const box = page.locator('.pl-message');
      expect(await box.getAttribute('data-level')).toBe('error');
      await page.getByRole('button', { name: 'Dismiss message' }).click();
      expect(await alertText(page)).toBe('');
      expect(await number(page, 'Density').getAttribute('aria-invalid')).toBeNull();
      expect(await number(page, 'Density').inputValue()).toBe('4');
      expect(errors).toEqual([]);
    });
  });

  it('drives the header car while hovered, and holds it still under prefers-reduced-motion', async () => {
    const moving = await withApp(openApp(), async ({ page, errors }) => {
      const car = page.locator('.pl-mascot-car');
      await page.locator('.pl-mascot').hover();
      expect(await car.evaluate((e) => e.getAnimations().length)).toBeGreaterThan(0);
      expect(await page.locator('.pl-mascot').getAttribute('aria-hidden')).toBe('true');
      return { errors };
    });

    await withApp(openApp({ reducedMotion: 'reduce' }), async (still) => {
      const car2 = still.page.locator('.pl-mascot-car');
      await still.page.locator('.pl-mascot').hover();
      expect(await car2.evaluate((e) => e.getAnimations().length)).toBe(0);
      expect(
        await still.page
          .locator('.pl-mascot-wheel')
          .first()
          .evaluate((e) => e.getAnimations().length),
      ).toBe(0);
      expect(moving.errors.concat(still.errors)).toEqual([]);
    });
  });
});
