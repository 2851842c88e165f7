// Typed values mean what they say: a number field commits on Enter or when it is left, never keystroke by
// keystroke; a refused value is shown next to its field and in the alert and changes nothing; Escape or
// leaving the field puts the document's value back; a slider drag or a run of arrow keys is one undo step.
import { afterAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import type {} from '../../src/testHook';
import { closeBrowser, openApp, withApp } from './harness';

afterAll(closeBrowser);

const field = (page: Page, name: string) => page.getByRole('spinbutton', { name, exact: true });
const slider = (page: Page, name: string) => page.getByRole('slider', { name: `${name} slider`, exact: true });
const setting = (page: Page, key: 'grain' | 'speed' | 'tension' | 'density') =>
  page.evaluate((k) => window.__pathlab!.store.doc.settings[k], key);
const alertText = async (page: Page) => ((await page.getByRole('alert').textContent()) ?? '').trim();
/** The text of the element the field's aria-errormessage names, or null when it names none. */
const inlineError = (page: Page, name: string) =>
  field(page, name).evaluate((input) => {
    const id = input.getAttribute('aria-errormessage');
    const el = id ? document.getElementById(id) : null;
    return el && !el.hidden && input.closest('.pl-row')?.contains(el) ? el.textContent : null;
  });

/** Types `text` key by key into an emptied field, checking after each key that nothing was committed. */
async function typeSlowly(page: Page, name: string, text: string, check: () => Promise<void>): Promise<void> {
  const input = field(page, name);
  await input.fill('');
  for (const ch of text) {
    await input.press(ch);
    await check();
  }
}

describe('typed values', () => {
  it('1000 in Grain applies nothing while typing and is refused on Enter, next to the field and in the alert; blur brings 16 back', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      await typeSlowly(page, 'Grain', '1000', async () => {
        expect(await setting(page, 'grain')).toBe(16);
      });
      await field(page, 'Grain').press('Enter');
      const message = 'Grain must be a whole number from 1 to 256 (got 1000).';
      expect(await inlineError(page, 'Grain')).toBe(message);
      expect(await alertText(page)).toBe(message);
      expect(await field(page, 'Grain').getAttribute('aria-invalid')).toBe('true');
      expect(await setting(page, 'grain')).toBe(16);
      expect(await page.getByRole('button', { name: 'Undo', exact: true }).isDisabled()).toBe(true);

      await field(page, 'Grain').blur();
      expect(await field(page, 'Grain').inputValue()).toBe('16');
      expect(await field(page, 'Grain').getAttribute('aria-invalid')).toBeNull();
      expect(await inlineError(page, 'Grain')).toBeNull();
      expect(await setting(page, 'grain')).toBe(16);
      expect(errors).toEqual([]);
    });
  });

  it('100000 in Target speed leaves the slider and the document at 200; Escape puts 200 back in the field', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      await typeSlowly(page, 'Target speed', '100000', async () => {
        expect(await setting(page, 'speed')).toBe(200);
        expect(await slider(page, 'Target speed').inputValue()).toBe('200');
      });
      await field(page, 'Target speed').press('Enter');
      const message = 'Target speed must be a number from 1 to 5000 px/s (got 100000).';
      expect(await inlineError(page, 'Target speed')).toBe(message);
      expect(await alertText(page)).toBe(message);
      expect(await slider(page, 'Target speed').inputValue()).toBe('200');
      await field(page, 'Target speed').press('Escape');
      expect(await field(page, 'Target speed').inputValue()).toBe('200');
      expect(await alertText(page)).toBe('');
      expect(await setting(page, 'speed')).toBe(200);
      expect(errors).toEqual([]);
    });
  });

  it('1e in Tension never applies 1, and 2.5 in Density never applies 2', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      await typeSlowly(page, 'Tension', '1e', async () => {
        expect(await setting(page, 'tension')).toBe(0.5);
      });
      await field(page, 'Tension').press('Enter');
      expect(await alertText(page)).toBe('Tension must be a number from 0 to 2.');
      expect(await setting(page, 'tension')).toBe(0.5);
      await field(page, 'Tension').press('Escape');
      expect(await field(page, 'Tension').inputValue()).toBe('0.5');

      await typeSlowly(page, 'Density', '2.5', async () => {
        expect(await setting(page, 'density')).toBe(4);
      });
      // Leaving the field is a commit too: refused, so the document keeps 4 and the field shows it again.
      await field(page, 'Density').blur();
      expect(await setting(page, 'density')).toBe(4);
      expect(await field(page, 'Density').inputValue()).toBe('4');
      expect(await alertText(page)).toBe('Density must be a whole number from 0 to 64 (got 2.5). Density stays 4.');
      expect(errors).toEqual([]);
    });
  });

  it('a later valid edit clears the old alert; a valid value commits on Enter or blur as one undo step', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      const undo = page.getByRole('button', { name: 'Undo', exact: true });
      await field(page, 'Grain').fill('1000');
      await field(page, 'Grain').press('Enter');
      expect(await alertText(page)).not.toBe('');
      await field(page, 'Density').fill('9');
      expect(await field(page, 'Grain').inputValue()).toBe('16');
      await field(page, 'Density').press('Enter');
      expect(await setting(page, 'density')).toBe(9);
      expect(await alertText(page)).toBe('');
      expect(await page.locator('[aria-invalid="true"]').count()).toBe(0);

      // Refused on Enter, then corrected: leaving the field applies the corrected value.
      await field(page, 'Grain').fill('400');
      await field(page, 'Grain').press('Enter');
      expect(await field(page, 'Grain').getAttribute('aria-invalid')).toBe('true');
      await field(page, 'Grain').fill('40');
      await field(page, 'Grain').blur();
      expect(await setting(page, 'grain')).toBe(40);
      expect(await field(page, 'Grain').getAttribute('aria-invalid')).toBeNull();
      expect(await alertText(page)).toBe('');
      await undo.click();
      expect(await setting(page, 'grain')).toBe(16);
      expect(await setting(page, 'density')).toBe(9);
      await undo.click();
      expect(await setting(page, 'density')).toBe(4);
      expect(await undo.isDisabled()).toBe(true);
      expect(errors).toEqual([]);
    });
  });

  it('a run of arrow keys on a slider, or on a number field, is one undo step; so is a slider drag', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      const undo = page.getByRole('button', { name: 'Undo', exact: true });
      await slider(page, 'Grain').focus();
      for (let k = 0; k < 5; k++) await page.keyboard.press('ArrowRight');
      expect(await setting(page, 'grain')).toBe(21);
      expect(await field(page, 'Grain').inputValue()).toBe('21');
      await field(page, 'Density').focus();
      for (let k = 0; k < 3; k++) await page.keyboard.press('ArrowUp');
      expect(await setting(page, 'density')).toBe(7);

      const box = (await slider(page, 'Tension').boundingBox())!;
      const y = box.y + box.height / 2;
      await page.mouse.move(box.x + box.width * 0.25, y);
      await page.mouse.down();
      await page.mouse.move(box.x + box.width * 0.5, y, { steps: 5 });
      await page.mouse.move(box.x + box.width * 0.6, y, { steps: 3 });
      await page.mouse.up();
      expect(await setting(page, 'tension')).toBeGreaterThan(1);

      await undo.click();
      expect(await setting(page, 'tension')).toBe(0.5);
      expect(await setting(page, 'density')).toBe(7);
      await undo.click();
      expect(await setting(page, 'density')).toBe(4);
      expect(await setting(page, 'grain')).toBe(21);
      await undo.click();
      expect(await setting(page, 'grain')).toBe(16);
      expect(await undo.isDisabled()).toBe(true);
      expect(errors).toEqual([]);
    });
  });
});
