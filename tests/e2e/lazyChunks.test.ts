// Parts loaded on first use (dynamic import()): the help sheet and the "Points" table load when first asked
// for, and one whose chunk cannot be fetched (offline before the service worker stored the app) says so in
// the alert instead of failing silently. The playback and the lower panel load after the first frame, when
// the page is idle: what is pressed or typed before they have loaded takes effect, and nothing is lost.
import type { Page } from 'playwright-core';
import { afterAll, describe, expect, inject, it } from 'vitest';
import { EXAMPLES } from '../../src/document/examples';
import { serialize } from '../../src/document/schema';
import { encodeShareHash } from '../../src/document/share';
import { EMPTY_DOCUMENT, type PathDocument } from '../../src/document/types';
import { VERSIONS_BUDGET_CHARS, VERSIONS_KEY } from '../../src/document/versions';
import { CURVE_NOTES } from '../../src/ui/help';
import { appStarted, closeBrowser, launchBrowser, openApp, reloadApp, withApp, type AppPage } from './harness';
import { AUTOSAVE_KEY, alertText, savedText, waitForSave } from './persistenceHelpers';
import { FIVE, canvasHash, clickCanvas, docPoints, dragThirdOfFive, nextFrames } from './editorHelpers';
import { pointCount } from './versionsHelpers';

afterAll(closeBrowser);

/** The autosaved document the held-back pages start from: three points, tension 0.5. */
const SAVED_DOC: PathDocument = {
  ...EMPTY_DOCUMENT,
  points: [
    { x: 200, y: 300 },
    { x: 450, y: 150 },
    { x: 700, y: 350 },
  ],
};
const SAVED = serialize(SAVED_DOC);
/** The same path measured with Simpson's rule: a method the first stage leaves out. */
const SAVED_SIMPSON = serialize({ ...SAVED_DOC, settings: { ...SAVED_DOC.settings, arcMethod: 'simpson' } });

interface HeldOptions {
  /** Refuse the chunk instead of holding it; 'once': refuse its first request, hold the later ones. */
  refuse?: boolean | 'once';
  /** The autosaved text the page starts from (null: nothing saved); default SAVED. */
  saved?: string | null;
  /** The chunk held back; default the one built after the first frame. */
  chunk?: string;
  /** What follows the app's URL, e.g. a share link's '#doc=…'. */
  path?: string;
}

/**
 * Opens the app on an autosaved text with one chunk (by default the one built after the first frame,
 * afterFirstFrame-*.js) held back, or refused when `refuse`; resolves once the page has asked for it (for
 * that chunk: once its first frame is drawn). `release` lets it through.
 */
async function openHeld(options: HeldOptions = {}): Promise<{ app: AppPage; release: () => void }> {
  const { refuse = false, saved = SAVED, chunk = 'afterFirstFrame', path = '' } = options;
  const browser = await launchBrowser();
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('console', (msg) => {
    if (msg.type() === 'error') errors.push(`console: ${msg.text()}`);
  });
  page.on('pageerror', (err) => errors.push(`pageerror: ${err.message}`));
  let release = (): void => undefined;
  const released = new Promise<void>((resolve) => {
    release = resolve;
  });
  let asked = (): void => undefined;
  const askedFor = new Promise<void>((resolve) => {
    asked = resolve;
  });
  let requests = 0;
  await page.route(new RegExp(`/assets/${chunk}-[\\w-]+\\.js$`), async (route) => {
    asked();
    requests++;
    if (refuse === true || (refuse === 'once' && requests === 1)) return route.abort('internetdisconnected');
    await released;
    return route.continue();
  });
  if (saved !== null) {
    await page.addInitScript(
      ([key, text]) => {
        localStorage.setItem(key!, text!);
      },
      [AUTOSAVE_KEY, saved],
    );
  }
  await page.goto(new URL(path, inject('baseURL')).href, { waitUntil: 'domcontentloaded' });
  await askedFor;
  return { app: { page, context, errors }, release };
}

/** Types `value` into the "Tension" field and commits it (Enter). */
async function typeTension(page: Page, value: string): Promise<void> {
  const tension = page.getByRole('spinbutton', { name: 'Tension', exact: true });
  await tension.fill(value);
  await tension.press('Enter');
}

/** The tension of a stored document's text; undefined when the text has none (or is null). */
function tensionOf(text: string | null): number | undefined {
  return (JSON.parse(text ?? '{}') as { settings?: { tension?: number } }).settings?.tension;
}

/** The canvas pixels of the curve's teal (green well over red): the drawn path. */
function curvePixels(page: Page): Promise<number> {
  return page.evaluate(() => {
    const canvas = document.querySelector<HTMLCanvasElement>('#editor')!;
    const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
    let n = 0;
    for (let i = 0; i < data.length; i += 4) if (data[i + 1]! > data[i]! + 60) n++;
    return n;
  });
}

describe('chunks loaded on first use', () => {
  it('"About the curves" is there folded from the start and shows every curve note when unfolded', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      const about = page.locator('details.pl-help');
      expect(await about.locator('summary').textContent()).toBe('About the curves');
      await about.locator('summary').click();
      const notes = about.locator('p > strong');
      await expect.poll(() => notes.allTextContents()).toEqual(CURVE_NOTES.map((n) => n.name));
      // Folding and unfolding again keeps one copy of the notes.
      await about.locator('summary').click();
      await about.locator('summary').click();
      expect(await notes.count()).toBe(CURVE_NOTES.length);
      expect(errors).toEqual([]);
    });
  });

  it('a help sheet or Points table that cannot be fetched is named in the alert, and nothing opens', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      const requested: string[] = [];
      await page.route(/\/assets\/(help|pointsTable)-[\w-]+\.js$/, (route) => {
        requested.push(new URL(route.request().url()).pathname);
        return route.abort('internetdisconnected');
      });
      const alert = page.getByRole('alert');

      await page.getByRole('button', { name: 'Help', exact: true }).click();
      await expect
        .poll(() => alert.textContent())
        .toMatch(/^The help sheet could not be loaded \(.+\)\. .*check the network connection.*try again\.$/);
      expect(await page.getByRole('dialog', { name: 'Help' }).count()).toBe(0);

      await page.getByText('Points', { exact: true }).click();
      await expect.poll(() => alert.textContent()).toMatch(/^The Points table could not be loaded \(.+\)\./);
      expect(await page.getByRole('table', { name: 'Points' }).count()).toBe(0);

      expect(requested.some((p) => p.includes('/help-'))).toBe(true);
      expect(requested.some((p) => p.includes('/pointsTable-'))).toBe(true);
      // The only console errors are the refused fetches themselves.
      for (const e of errors) expect(e).toMatch(/Failed to load resource/);
    });
  });

  it('the walker loads only when a document asks for it, and one that cannot be fetched is named in the alert', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      const requested: string[] = [];
      await page.route(/\/assets\/walker-[\w-]+\.js$/, (route) => {
        requested.push(new URL(route.request().url()).pathname);
        return route.abort('internetdisconnected');
      });
      await page.getByRole('button', { name: 'Figure-eight', exact: false }).waitFor();
      expect(requested).toEqual([]);
      // The figure-eight example drives the walker.
      await page.getByRole('combobox', { name: 'Example', exact: true }).selectOption('figure-eight');
      await expect
        .poll(() => page.getByRole('alert').textContent())
        .toMatch(/^The walker sprite could not be loaded \(.+\)\. .*check the network connection.*try again\.$/);
      expect(requested.length).toBeGreaterThan(0);
      for (const e of errors) expect(e).toMatch(/Failed to load resource/);
    });
  });

  it('a saved path whose reader cannot be fetched turns autosave off, and the save is never overwritten', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      const saved = serialize({
        ...EMPTY_DOCUMENT,
        points: [
          { x: 100, y: 100 },
          { x: 300, y: 200 },
        ],
      });
      await page.evaluate(
        ([key, text]) => {
          window.localStorage.setItem(key!, text!);
        },
        [AUTOSAVE_KEY, saved],
      );
      const requested: string[] = [];
      await page.route(/\/assets\/(restoreSaved|schema|validate)-[\w-]+\.js$/, (route) => {
        requested.push(new URL(route.request().url()).pathname);
        return route.abort('internetdisconnected');
      });
      await reloadApp(page);
      await expect
        .poll(() => alertText(page))
        .toMatch(/^Autosave is off: the reader of your autosaved path could not be loaded \(.+\)\. .*not overwritten/);
      expect(requested.length).toBeGreaterThan(0);
      // The page works (a click adds a point), and the save stays as it was well past the autosave delay.
      await page.locator('#editor').click({ position: { x: 200, y: 200 } });
      await expect.poll(() => pointCount(page)).toBe(1);
      await page.waitForTimeout(1000);
      expect(await savedText(page)).toBe(saved);
      for (const e of errors) expect(e).toMatch(/Failed to load resource/);
    });
  });

  it('before the playback and the lower panel have loaded, the restored path is drawn and Play plays once they have', async () => {
    const { app, release } = await openHeld();
    await withApp(Promise.resolve(app), async ({ page, errors }) => {
      // The first frame is drawn: the restored path is on the canvas, the upper panel is built.
      expect(await curvePixels(page)).toBeGreaterThan(200);
      expect(await page.getByRole('group', { name: 'Path', exact: true }).count()).toBe(1);
      expect(await page.getByRole('heading', { name: 'Motion plots' }).count()).toBe(0);
      expect(await page.getByRole('button', { name: 'Export JSON' }).count()).toBe(0);
      const play = page.getByRole('button', { name: 'Play', exact: true });
      await play.click();
      release();
      await appStarted(page);
      await expect.poll(() => page.evaluate(() => window.__pathlab!.animation.clock.playing)).toBe(true);
      expect(await page.getByRole('button', { name: 'Pause', exact: true }).count()).toBe(1);
      await page.getByRole('heading', { name: 'Motion plots' }).waitFor();
      await page.getByRole('button', { name: 'Export JSON' }).waitFor();
      expect(errors).toEqual([]);
    });
  });

  it('an edit made before autosave has loaded is saved once it has', async () => {
    const { app, release } = await openHeld();
    await withApp(Promise.resolve(app), async ({ page, errors }) => {
      await typeTension(page, '0.8');
      // Nothing can save it yet.
      await page.waitForTimeout(400);
      expect(await savedText(page)).toBe(SAVED);
      release();
      await appStarted(page);
      expect(tensionOf(await waitForSave(page))).toBe(0.8);
      expect(errors).toEqual([]);
    });
  });

  it('an example chosen before Recent has loaded waits for it, so that the work in hand is kept there', async () => {
    const { app, release } = await openHeld();
    await withApp(Promise.resolve(app), async ({ page, errors }) => {
      await page.getByRole('combobox', { name: 'Example', exact: true }).selectOption('tension');
      await page.waitForTimeout(200);
      expect(await page.evaluate((key) => localStorage.getItem(key), VERSIONS_KEY)).toBeNull();
      release();
      await appStarted(page);
      const tension = EXAMPLES.find((e) => e.id === 'tension')!;
      await expect.poll(() => pointCount(page)).toBe(tension.doc.points.length);
      const index = JSON.parse((await page.evaluate((key) => localStorage.getItem(key), VERSIONS_KEY)) ?? '[]') as {
        points: number | null;
      }[];
      expect(index.map((e) => e.points)).toEqual([3]);
      expect(errors).toEqual([]);
    });
  });

  it("an example offered on the empty canvas, hovered before the lower panel has loaded, gets its description's title", async () => {
    const { app } = await openHeld({ saved: null });
    await withApp(Promise.resolve(app), async ({ page, errors }) => {
      const offer = page.getByRole('group', { name: 'Start from an example' });
      const eight = offer.getByRole('button', { name: 'Figure-eight', exact: true });
      // The descriptions come with the examples' documents: nothing has fetched them yet.
      expect(await eight.getAttribute('title')).toBeNull();
      await eight.hover();
      const description = EXAMPLES.find((e) => e.id === 'figure-eight')!.description;
      await expect.poll(() => eight.getAttribute('title')).toBe(description);
      expect(errors).toEqual([]);
    });
  });

  it('when the playback and the lower panel cannot be fetched, the alert says so and the path stays drawn', async () => {
    const { app } = await openHeld({ refuse: true });
    await withApp(Promise.resolve(app), async ({ page, errors }) => {
      await expect
        .poll(() => alertText(page))
        .toMatch(
          /^The playback, autosave and the lower panel could not be loaded \(.+\)\. .*check the network connection/,
        );
      expect(await curvePixels(page)).toBeGreaterThan(200);
      // Nothing writes over the save this page never got to keep.
      await page.waitForTimeout(400);
      expect(await savedText(page)).toBe(SAVED);
      for (const e of errors) expect(e).toMatch(/Failed to load resource/);
    });
  });

  it('when the lower panel cannot be fetched, a chosen example still loads, its documents fetched on their own', async () => {
    const { app } = await openHeld({ refuse: true });
    await withApp(Promise.resolve(app), async ({ page }) => {
      await expect.poll(() => alertText(page)).toMatch(/could not be loaded/);
      const before = await curvePixels(page);
      const select = page.getByRole('combobox', { name: 'Example', exact: true });
      await select.selectOption('race-track');
      const about = () =>
        select.evaluate((s) => document.getElementById(s.getAttribute('aria-describedby')!)!.textContent);
      await expect.poll(about).toBe(EXAMPLES.find((e) => e.id === 'race-track')!.description);
      await expect.poll(() => curvePixels(page)).not.toBe(before);
    });
  });

  it("when the lower panel cannot be fetched, a curve kind chosen then waits for the model's parts alone", async () => {
    const { app } = await openHeld({ refuse: true });
    await withApp(Promise.resolve(app), async ({ page }) => {
      await expect.poll(() => alertText(page)).toMatch(/^The playback, autosave and the lower panel could not/);
      const before = await curvePixels(page);
      const curve = page.getByLabel('Curve', { exact: true });
      await curve.selectOption('natural');
      await expect.poll(() => curvePixels(page)).not.toBe(before);
      expect(await curve.inputValue()).toBe('natural');
      expect(await alertText(page)).toMatch(/^The playback, autosave and the lower panel could not/);
    });
    // The parts refused too: the alert names them, and the controls show the document's kind again.
    const none = await openHeld({ refuse: true, chunk: '(?:afterFirstFrame|modelParts)' });
    await withApp(Promise.resolve(none.app), async ({ page }) => {
      await expect.poll(() => alertText(page)).toMatch(/could not be loaded/);
      const curve = page.getByLabel('Curve', { exact: true });
      await curve.selectOption('natural');
      await expect.poll(() => alertText(page)).toMatch(/^The curve kinds and arc-length methods could not be loaded/);
      await expect.poll(() => curve.inputValue()).toBe('cardinal');
    });
  });

  it('points added to an empty page before the curve math has loaded get their curve once it has, as a redraw draws it', async () => {
    const { app, release } = await openHeld({ saved: null });
    await withApp(Promise.resolve(app), async ({ page, errors }) => {
      for (const p of FIVE) await clickCanvas(page, p);
      await dragThirdOfFive(page);
      await nextFrames(page);
      // The points and their polygon, without the curve: an empty page does not fetch the math a restored
      // path's first frame waits for (its curve math comes with the chunk after the first frame).
      const held = await canvasHash(page);
      // (The selected point's ring is teal too: a few pixels, not a curve's.)
      const heldTeal = await curvePixels(page);
      expect(await page.getByRole('button', { name: 'Play', exact: true }).isDisabled()).toBe(true);
      const fetched = await page.evaluate(() => performance.getEntriesByType('resource').map((e) => e.name));
      expect(fetched.filter((url) => /\/pathMath-/.test(url))).toEqual([]);
      release();
      await appStarted(page);
      expect((await docPoints(page))[2]).toEqual({ x: 500, y: 260 });
      await expect.poll(() => curvePixels(page)).toBeGreaterThan(heldTeal + 500);
      await nextFrames(page);
      const derived = await canvasHash(page);
      expect(derived).not.toBe(held);
      // Off and on again: two full redraws of the static layer give the picture the parts' arrival drew.
      const polygon = page.getByRole('checkbox', { name: 'Show control polygon' });
      await polygon.click();
      await nextFrames(page);
      expect(await canvasHash(page)).not.toBe(derived);
      await polygon.click();
      await nextFrames(page);
      expect(await canvasHash(page)).toBe(derived);
      expect(await page.getByRole('button', { name: 'Play', exact: true }).isEnabled()).toBe(true);
      expect(errors).toEqual([]);
    });
  });

  it('when the chunk after the first frame cannot be fetched, points added get their curve from the parts alone', async () => {
    const { app } = await openHeld({ saved: null, refuse: true });
    await withApp(Promise.resolve(app), async ({ page }) => {
      await expect.poll(() => alertText(page)).toMatch(/^The playback, autosave and the lower panel could not/);
      for (const p of FIVE) await clickCanvas(page, p);
      await expect.poll(() => curvePixels(page)).toBeGreaterThan(200);
    });
  });

  it('when no curve math can be fetched, the alert says so, and the next point added fetches it again', async () => {
    const { app } = await openHeld({ saved: null, refuse: true, chunk: '(?:afterFirstFrame|modelParts)' });
    await withApp(Promise.resolve(app), async ({ page }) => {
      await expect.poll(() => alertText(page)).toMatch(/could not be loaded/);
      for (const p of FIVE.slice(0, 3)) await clickCanvas(page, p);
      await expect.poll(() => alertText(page)).toMatch(/^The curve kinds and arc-length methods could not be loaded/);
      expect(await page.getByRole('button', { name: 'Play', exact: true }).isDisabled()).toBe(true);
      // Back online.
      await page.unrouteAll();
      await clickCanvas(page, FIVE[3]!);
      await expect.poll(() => curvePixels(page)).toBeGreaterThan(200);
      expect(await page.getByRole('button', { name: 'Play', exact: true }).isEnabled()).toBe(true);
    });
  });

  it('a restored path is drawn with its curve in its first frame: its math is fetched before it', async () => {
    const { app, release } = await openHeld({ chunk: 'pathMath' });
    await withApp(Promise.resolve(app), async ({ page, errors }) => {
      await page.waitForTimeout(300);
      // Nothing is drawn while the math is held back: the first frame waits for it.
      expect(await page.getByRole('group', { name: 'Path', exact: true }).count()).toBe(0);
      release();
      await page.getByRole('group', { name: 'Path', exact: true }).waitFor();
      expect(await curvePixels(page)).toBeGreaterThan(200);
      await appStarted(page);
      expect(errors).toEqual([]);
    });
  });

  it('a curve kind or arc-length method chosen before its code has loaded is used once it has; a later choice wins', async () => {
    const { app, release } = await openHeld();
    await withApp(Promise.resolve(app), async ({ page, errors }) => {
      const method = page.getByLabel('Arc-length method', { exact: true });
      await method.selectOption('simpson');
      await method.selectOption('chords');
      await page.getByLabel('Curve', { exact: true }).selectOption('natural');
      release();
      await appStarted(page);
      await expect.poll(() => page.evaluate(() => window.__pathlab!.model.arc.method)).toBe('chords');
      await expect.poll(() => page.evaluate(() => window.__pathlab!.model.doc?.settings.kind)).toBe('natural');
      expect(await page.evaluate(() => window.__pathlab!.store.doc.settings.arcMethod)).toBe('chords');
      expect(await method.inputValue()).toBe('chords');
      expect(await alertText(page)).toBe('');
      expect(errors).toEqual([]);
    });
    // Chosen, then the default chosen again: the default, at once, stays.
    const again = await openHeld();
    await withApp(Promise.resolve(again.app), async ({ page, errors }) => {
      const method = page.getByLabel('Arc-length method', { exact: true });
      await method.selectOption('simpson');
      await method.selectOption('gauss');
      again.release();
      await appStarted(page);
      await page.waitForTimeout(200);
      expect(await page.evaluate(() => window.__pathlab!.store.doc.settings.arcMethod)).toBe('gauss');
      expect(await method.inputValue()).toBe('gauss');
      expect(errors).toEqual([]);
    });
  });

  it('a curve kind chosen before its code has loaded, then undone by Undo, is not used once it has', async () => {
    const { app, release } = await openHeld();
    await withApp(Promise.resolve(app), async ({ page, errors }) => {
      await typeTension(page, '0.8');
      const curve = page.getByLabel('Curve', { exact: true });
      await curve.selectOption('natural');
      // Undo steps back over the choice as over any edit: the tension and the curve go back.
      await page.getByRole('button', { name: 'Undo', exact: true }).click();
      expect(await curve.inputValue()).toBe('cardinal');
      release();
      await appStarted(page);
      await page.waitForTimeout(300);
      expect(await page.evaluate(() => window.__pathlab!.store.doc.settings.tension)).toBe(0.5);
      expect(await page.evaluate(() => window.__pathlab!.store.doc.settings.kind)).toBe('cardinal');
      expect(await curve.inputValue()).toBe('cardinal');
      expect(errors).toEqual([]);
    });
  });

  it('an arc-length method chosen after an example, both waiting for their code, is used on the example', async () => {
    const { app, release } = await openHeld();
    await withApp(Promise.resolve(app), async ({ page, errors }) => {
      await page.getByRole('combobox', { name: 'Example', exact: true }).selectOption('tension');
      await page.getByLabel('Arc-length method', { exact: true }).selectOption('simpson');
      release();
      await appStarted(page);
      const tension = EXAMPLES.find((e) => e.id === 'tension')!;
      await expect.poll(() => pointCount(page)).toBe(tension.doc.points.length);
      await expect.poll(() => page.evaluate(() => window.__pathlab!.store.doc.settings.arcMethod)).toBe('simpson');
      expect(await page.evaluate(() => window.__pathlab!.model.arc.method)).toBe('simpson');
      expect(errors).toEqual([]);
    });
  });

  it("a restored path of another curve kind or arc-length method waits for the model's parts", async () => {
    const kb = serialize({ ...SAVED_DOC, settings: { ...SAVED_DOC.settings, kind: 'kochanek-bartels' } });
    // The chunk of the parts (which holds the other kinds' fills), and one that it imports (the curve math
    // that pathMath shares).
    for (const [saved, chunk] of [
      [SAVED_SIMPSON, 'modelParts'],
      [kb, 'markers'],
    ] as const) {
      const { app, release } = await openHeld({ saved, chunk });
      await withApp(Promise.resolve(app), async ({ page, errors }) => {
        await page.waitForTimeout(400);
        expect(await curvePixels(page)).toBe(0);
        release();
        await appStarted(page);
        expect(await curvePixels(page)).toBeGreaterThan(200);
        const settings = await page.evaluate(() => window.__pathlab!.model.doc?.settings);
        const method = await page.evaluate(() => window.__pathlab!.model.arc.method);
        expect([settings?.kind, method]).toEqual(
          saved === kb ? ['kochanek-bartels', 'gauss'] : ['cardinal', 'simpson'],
        );
        expect(errors).toEqual([]);
      });
    }
    // Refused (offline before the service worker stored the app): the alert says so, and the save is kept.
    const refused = await openHeld({ saved: SAVED_SIMPSON, chunk: 'modelParts', refuse: true });
    await withApp(Promise.resolve(refused.app), async ({ page }) => {
      await expect.poll(() => alertText(page)).toMatch(/could not be loaded/);
      await page.waitForTimeout(400);
      expect(await savedText(page)).toBe(SAVED_SIMPSON);
    });
  });

  it('a restored path whose code is refused before its first frame opens with its points, its curve following', async () => {
    // The preload before the first frame is refused (a network blip); the after-first-frame chunk's is not.
    const { app, release } = await openHeld({ saved: SAVED_SIMPSON, chunk: 'modelParts', refuse: 'once' });
    await withApp(Promise.resolve(app), async ({ page, errors }) => {
      // The first frame: the points without their curve, and nothing to play yet.
      await page.getByRole('group', { name: 'Path', exact: true }).waitFor();
      await nextFrames(page);
      expect(await curvePixels(page)).toBe(0);
      expect(await page.getByRole('button', { name: 'Play', exact: true }).isDisabled()).toBe(true);
      release();
      await appStarted(page);
      expect(await page.evaluate(() => window.__pathlab!.store.doc.points.length)).toBe(3);
      expect(await page.evaluate(() => window.__pathlab!.model.arc.method)).toBe('simpson');
      await expect.poll(() => curvePixels(page)).toBeGreaterThan(200);
      expect(await page.getByRole('button', { name: 'Play', exact: true }).isEnabled()).toBe(true);
      expect(await alertText(page)).toBe('');
      // The next edit is saved over the restored path.
      await typeTension(page, '0.8');
      const saved = JSON.parse(await waitForSave(page)) as { points: unknown[]; settings: { arcMethod: string } };
      expect(saved.points.length).toBe(3);
      expect(saved.settings.arcMethod).toBe('simpson');
      expect(errors.filter((e) => !/Failed to load resource/.test(e))).toEqual([]);
    });
  });

  it('an edit to a restored path held without its curve is one undo step on it once the curve has come', async () => {
    const { app, release } = await openHeld({ saved: SAVED_SIMPSON, chunk: 'modelParts', refuse: 'once' });
    await withApp(Promise.resolve(app), async ({ page, errors }) => {
      await typeTension(page, '0.8');
      await expect.poll(() => page.getByRole('button', { name: 'Undo', exact: true }).isEnabled()).toBe(true);
      expect(await curvePixels(page)).toBe(0);
      release();
      await appStarted(page);
      await expect.poll(() => curvePixels(page)).toBeGreaterThan(200);
      const doc = () => page.evaluate(() => window.__pathlab!.store.doc);
      expect((await doc()).settings).toMatchObject({ tension: 0.8, arcMethod: 'simpson' });
      await page.getByRole('button', { name: 'Undo', exact: true }).click();
      expect((await doc()).points.length).toBe(3);
      expect((await doc()).settings.tension).toBe(0.5);
      expect(errors.filter((e) => !/Failed to load resource/.test(e))).toEqual([]);
    });
  });

  it('a restored path whose curve code never loads keeps its points, and an edit to it is saved on leaving', async () => {
    const { app } = await openHeld({ saved: SAVED_SIMPSON, chunk: 'modelParts', refuse: true });
    await withApp(Promise.resolve(app), async ({ page }) => {
      await typeTension(page, '0.8');
      await expect.poll(() => page.getByRole('button', { name: 'Undo', exact: true }).isEnabled()).toBe(true);
      await page.waitForTimeout(500);
      expect(await curvePixels(page)).toBe(0);
      const other = await otherTab(app);
      await page.goto('about:blank');
      const saved = JSON.parse((await other.evaluate((key) => localStorage.getItem(key), AUTOSAVE_KEY)) ?? '{}') as {
        points: unknown[];
        settings: { tension: number; arcMethod: string };
      };
      expect(saved.points.length).toBe(3);
      expect(saved.settings).toMatchObject({ tension: 0.8, arcMethod: 'simpson' });
    });
  });

  it('a restored path opened before its math could be fetched is framed with its curve once the curve has come', async () => {
    // A closed curve through a square's corners bulges out of the square, by an eighth of its side.
    const square = serialize({
      ...EMPTY_DOCUMENT,
      points: [
        { x: 100, y: 100 },
        { x: 900, y: 100 },
        { x: 900, y: 900 },
        { x: 100, y: 900 },
      ],
      settings: { ...EMPTY_DOCUMENT.settings, closed: true },
    });
    /** Whether every sample of the curve lies on the canvas, under the view. */
    const curveOnCanvas = (page: Page) =>
      page.evaluate(() => {
        const { model, state } = window.__pathlab!;
        const rect = document.querySelector('#editor')!.getBoundingClientRect();
        const s = model.samples;
        if (s.length === 0) return null;
        for (let i = 0; i < s.length; i += 2) {
          const x = s[i]! * state.view.scale + state.view.offsetX;
          const y = s[i + 1]! * state.view.scale + state.view.offsetY;
          if (x < 0 || x > rect.width || y < 0 || y > rect.height) return false;
        }
        return true;
      });
    // With its math, the path is framed with its curve from its first frame.
    const loaded = await openHeld({ saved: square });
    await withApp(Promise.resolve(loaded.app), async ({ page }) => {
      loaded.release();
      await appStarted(page);
      expect(await curveOnCanvas(page)).toBe(true);
    });
    const { app } = await openHeld({ saved: square, chunk: 'pathMath', refuse: true });
    await withApp(Promise.resolve(app), async ({ page, errors }) => {
      await appStarted(page);
      await expect.poll(() => curvePixels(page)).toBeGreaterThan(200);
      expect(await curveOnCanvas(page)).toBe(true);
      expect(errors.filter((e) => !/Failed to load resource/.test(e))).toEqual([]);
    });
    // A view zoomed before the curve has come is kept as it is.
    const zoomed = await openHeld({ saved: square, chunk: '(?:pathMath|afterFirstFrame)', refuse: 'once' });
    await withApp(Promise.resolve(zoomed.app), async ({ page }) => {
      await page.getByRole('group', { name: 'Path', exact: true }).waitFor();
      const box = (await page.locator('#editor').boundingBox())!;
      await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
      await page.mouse.wheel(0, -200);
      await nextFrames(page);
      zoomed.release();
      await appStarted(page);
      await expect.poll(() => page.evaluate(() => window.__pathlab!.model.derived)).toBe(true);
      // Zoomed in about the middle: the corners, and the curve through them, are off the canvas.
      expect(await curveOnCanvas(page)).toBe(false);
      expect((await page.evaluate(() => window.__pathlab!.state.view)).scale).toBeGreaterThan(0.9);
    });
  });

  it("a restored path of more than 200 points waits for its control points' stamping; a short one does not", async () => {
    const many = serialize({
      ...EMPTY_DOCUMENT,
      points: Array.from({ length: 300 }, (_, k) => ({ x: 40 + (k % 30) * 25, y: 60 + Math.floor(k / 30) * 50 })),
    });
    const long = await openHeld({ saved: many, chunk: 'snappedDots' });
    await withApp(Promise.resolve(long.app), async ({ page, errors }) => {
      await page.waitForTimeout(500);
      expect(await curvePixels(page)).toBe(0);
      long.release();
      await appStarted(page);
      expect(await curvePixels(page)).toBeGreaterThan(200);
      expect(errors).toEqual([]);
    });
    // A short path's first frame does not wait (the stamping comes with the parts built after it).
    const short = await openHeld({ chunk: 'snappedDots' });
    await withApp(Promise.resolve(short.app), async ({ page }) => {
      await expect.poll(() => curvePixels(page)).toBeGreaterThan(200);
      short.release();
      await appStarted(page);
    });
  });
});

/** `n` points along a line. */
const linePoints = (n: number, y = 500) => Array.from({ length: n }, (_, k) => ({ x: 100 + 60 * k, y }));

/** A document of `n` points along a line, as another tab, a file or a link would bring it. */
const line = (n: number, y = 500) => serialize({ ...EMPTY_DOCUMENT, points: linePoints(n, y) });

/** A second page of the same origin (the app's icon, so no app runs in it): another tab's storage. */
async function otherTab(app: AppPage): Promise<Page> {
  const other = await app.context.newPage();
  await other.goto(new URL('favicon.svg', inject('baseURL')).href);
  return other;
}

describe('what happens before the parts built after the first frame have loaded', () => {
  it('a file dropped on the canvas does not navigate away, and opens once the File section has loaded', async () => {
    const { app, release } = await openHeld();
    await withApp(Promise.resolve(app), async ({ page, errors }) => {
      const prevented = await page.evaluate((text) => {
        const canvas = document.querySelector<HTMLCanvasElement>('#editor')!;
        const dt = new DataTransfer();
        dt.items.add(new File([text], 'dropped.json', { type: 'application/json' }));
        const r = canvas.getBoundingClientRect();
        const at = { clientX: r.left + 50, clientY: r.top + 50, bubbles: true, cancelable: true, dataTransfer: dt };
        const over = new DragEvent('dragover', at);
        canvas.dispatchEvent(over);
        const drop = new DragEvent('drop', at);
        canvas.dispatchEvent(drop);
        // Not prevented, the browser opens the dropped file in place of the page.
        return [over.defaultPrevented, drop.defaultPrevented];
      }, line(5));
      expect(prevented).toEqual([true, true]);
      release();
      await appStarted(page);
      await expect.poll(() => pointCount(page)).toBe(5);
      expect(errors).toEqual([]);
    });
  });

  it("an edit made before autosave has loaded is saved over the restored save without filing it as another tab's", async () => {
    const { app, release } = await openHeld();
    await withApp(Promise.resolve(app), async ({ page, errors }) => {
      await typeTension(page, '0.8');
      release();
      await appStarted(page);
      await waitForSave(page);
      // As for an edit after autosave has loaded: the restored save is this tab's own, overwritten as it is.
      expect(await page.evaluate((key) => localStorage.getItem(key), VERSIONS_KEY)).toBeNull();
      expect(errors).toEqual([]);
    });
  });

  it('an edit made before autosave has loaded is saved over a restored save too long for Recent', async () => {
    // 100,000 points, more than the 3,000,000 characters Recent keeps of one text.
    const big = serialize({
      ...EMPTY_DOCUMENT,
      points: Array.from({ length: 100_000 }, (_, k) => ({
        x: 100 + (k % 1000) * 0.123456789012,
        y: 100 + Math.floor(k / 1000) * 3.123456789012,
      })),
    });
    expect(big.length).toBeGreaterThan(VERSIONS_BUDGET_CHARS);
    const { app, release } = await openHeld({ saved: big });
    await withApp(Promise.resolve(app), async ({ page, errors }) => {
      // Its geometry computed, the restored path is the document.
      await expect.poll(() => page.locator('#editor').getAttribute('aria-busy'), { timeout: 20_000 }).toBe('false');
      await typeTension(page, '0.8');
      // The edit's geometry is computed in steps too: it is the document once the canvas is no longer busy.
      await page.waitForTimeout(500);
      await expect.poll(() => page.locator('#editor').getAttribute('aria-busy'), { timeout: 20_000 }).toBe('false');
      release();
      await appStarted(page);
      await expect.poll(async () => tensionOf(await savedText(page)), { timeout: 10_000 }).toBe(0.8);
      expect(await alertText(page)).not.toMatch(/Autosave paused/);
      expect(errors).toEqual([]);
    });
  });

  it("another tab's save made before the File section has loaded is offered once it has", async () => {
    const { app, release } = await openHeld();
    await withApp(Promise.resolve(app), async ({ page, errors }) => {
      const other = await otherTab(app);
      await other.evaluate(
        ([key, text]) => {
          localStorage.setItem(key!, text!);
        },
        [AUTOSAVE_KEY, line(4)],
      );
      release();
      await appStarted(page);
      const prompt = page.getByRole('group', { name: 'Another tab saved' });
      await expect.poll(() => prompt.isVisible(), { timeout: 5000 }).toBe(true);
      expect(await prompt.textContent()).toMatch(/Another tab saved a different version .*\(4 points\)/);
      expect(errors).toEqual([]);
    });
  });

  it('an edit made before autosave has loaded is saved when the page is left before it has', async () => {
    const { app } = await openHeld();
    await withApp(Promise.resolve(app), async ({ page }) => {
      await typeTension(page, '0.8');
      const other = await otherTab(app);
      // Leaving the page (closing the tab, following a link) fires pagehide.
      await page.goto('about:blank');
      const saved = await other.evaluate((key) => localStorage.getItem(key), AUTOSAVE_KEY);
      expect(tensionOf(saved)).toBe(0.8);
    });
  });

  it("an edit written on leaving the page, which then comes back (back/forward cache), is not kept as another tab's", async () => {
    const { app, release } = await openHeld();
    await withApp(Promise.resolve(app), async ({ page, errors }) => {
      await typeTension(page, '0.8');
      await page.waitForTimeout(300);
      // Left for the back/forward cache, and shown again: the page is the same, its stand-ins have written.
      await page.evaluate(() => window.dispatchEvent(new PageTransitionEvent('pagehide', { persisted: true })));
      expect(tensionOf(await savedText(page))).toBe(0.8);
      release();
      await appStarted(page);
      await typeTension(page, '0.6');
      expect(tensionOf(await waitForSave(page))).toBe(0.6);
      expect(await page.evaluate((key) => localStorage.getItem(key), VERSIONS_KEY)).toBeNull();
      expect(await page.getByRole('group', { name: 'Another tab saved' }).isVisible()).toBe(false);
      expect(errors).toEqual([]);
    });
  });

  it('a share link opened over points added before it loaded is one undo step', async () => {
    const link = await encodeShareHash({
      ...EMPTY_DOCUMENT,
      points: [
        { x: 100, y: 100 },
        { x: 300, y: 150 },
        { x: 500, y: 100 },
      ],
    });
    const { app, release } = await openHeld({ saved: null, path: link });
    await withApp(Promise.resolve(app), async ({ page, errors }) => {
      // The first frame shows the empty page: the user starts drawing.
      const canvas = page.locator('#editor');
      await canvas.click({ position: { x: 200, y: 400 } });
      await canvas.click({ position: { x: 400, y: 450 } });
      await expect.poll(() => page.getByRole('button', { name: 'Undo', exact: true }).isEnabled()).toBe(true);
      release();
      await appStarted(page);
      await expect.poll(() => pointCount(page)).toBe(3);
      expect(await alertText(page)).toMatch(/Undo brings back your previous path/);
      await page.getByRole('button', { name: 'Undo', exact: true }).click();
      expect(await pointCount(page)).toBe(2);
      expect(errors).toEqual([]);
    });
  });
  it('an example chosen before a share link in the URL has opened wins over the link, as the newer choice', async () => {
    const link = await encodeShareHash({ ...EMPTY_DOCUMENT, points: linePoints(3) });
    const { app, release } = await openHeld({ saved: null, path: link });
    await withApp(Promise.resolve(app), async ({ page, errors }) => {
      await page.getByRole('combobox', { name: 'Example', exact: true }).selectOption('tension');
      release();
      await appStarted(page);
      const tension = EXAMPLES.find((e) => e.id === 'tension')!;
      await expect.poll(() => pointCount(page)).toBe(tension.doc.points.length);
      // The link, decoded after the choice, does not replace it.
      await page.waitForTimeout(1000);
      expect(await pointCount(page)).toBe(tension.doc.points.length);
      expect(errors).toEqual([]);
    });
  });
});
