import { afterAll, describe, expect, it } from 'vitest';
import { parseDocument, serialize } from '../../src/document/schema';
import type { PathDocument } from '../../src/document/types';
import { clickCanvas, docJSON, nextFrames } from './editorHelpers';
import {
  closeBrowser,
  openApp,
  prepare,
  reloadApp,
  screenshot,
  withApp,
  type AppPage,
  type OpenOptions,
} from './harness';
import {
  alertText,
  cspViolations,
  downloadFrom,
  downloadText,
  dropFile,
  importFile,
  recordCspViolations,
  waitForSave,
} from './persistenceHelpers';

afterAll(closeBrowser);

const CLICKS = [
  { x: 180, y: 420 },
  { x: 320, y: 200 },
  { x: 470, y: 460 },
  { x: 610, y: 240 },
  { x: 760, y: 430 },
];

/** Opens the app (CSP violations recorded) and draws a path with some non-default settings. */
async function openWithPath(options: OpenOptions = {}): Promise<AppPage> {
  return prepare(await openApp({ initScript: recordCspViolations, ...options }), async (page) => {
    await page.getByLabel('Path editor').waitFor();
    for (const p of CLICKS) await clickCanvas(page, p);
    await page.getByRole('combobox', { name: 'Curve', exact: true }).selectOption('b-spline');
    await page.getByRole('spinbutton', { name: 'Grain', exact: true }).fill('40');
    await page.getByRole('spinbutton', { name: 'Grain', exact: true }).press('Enter');
    await page.getByRole('checkbox', { name: 'Closed', exact: true }).check();
    await nextFrames(page);
  });
}

const docOf = async (page: import('playwright-core').Page): Promise<PathDocument> =>
  JSON.parse(await docJSON(page)) as PathDocument;

describe('autosave', () => {
  it('a reload restores the document exactly', async () => {
    await withApp(openWithPath(), async ({ page, errors }) => {
      const before = await docJSON(page);
      expect((JSON.parse(before) as PathDocument).points).toHaveLength(5);
      const saved = await waitForSave(page);
      expect(parseDocument(saved)).toEqual({ ok: true, doc: JSON.parse(before) as PathDocument });
      await reloadApp(page);
      await nextFrames(page);
      expect(await docJSON(page)).toBe(before);
      expect(await page.getByRole('combobox', { name: 'Curve', exact: true }).inputValue()).toBe('b-spline');
      expect(await page.getByRole('spinbutton', { name: 'Grain', exact: true }).inputValue()).toBe('40');
      expect(await page.getByText('Autosave on', { exact: false }).count()).toBe(1);
      await screenshot(page, 'persistence-reload');
      expect(await cspViolations(page)).toEqual([]);
      expect(errors).toEqual([]);
    });
  });

  it('with storage blocked the app still edits and warns', async () => {
    await withApp(
      openWithPath({
        initScript: () => {
          Object.defineProperty(window, 'localStorage', {
            get() {
              throw new DOMException(
                'The document is sandboxed and lacks the allow-same-origin flag.',
                'SecurityError',
              );
            },
          });
        },
      }),
      async ({ page, errors }) => {
        expect((await docOf(page)).points).toHaveLength(5);
        expect(await alertText(page)).toMatch(/Autosave is off.*SecurityError.*Export JSON/);
        expect(await page.getByRole('status').filter({ hasText: 'Autosave is off' }).count()).toBe(1);
        await clickCanvas(page, { x: 900, y: 300 });
        await page.waitForTimeout(400);
        expect((await docOf(page)).points).toHaveLength(6);
        await page.getByRole('button', { name: 'Undo', exact: true }).click();
        expect((await docOf(page)).points).toHaveLength(5);
        await screenshot(page, 'persistence-storage-blocked');
        expect(errors).toEqual([]);
      },
    );
  });

  it('with storage full the app keeps working and says the changes are not saved', async () => {
    await withApp(
      openWithPath({
        initScript: () => {
          Storage.prototype.setItem = function () {
            throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
          };
        },
      }),
      async ({ page, errors }) => {
        await page.waitForTimeout(400);
        expect(await alertText(page)).toMatch(/storage for this site is full/);
        expect(await page.getByRole('status').filter({ hasText: 'Autosave failed: use Export JSON' }).count()).toBe(1);
        expect((await docOf(page)).points).toHaveLength(5);
        expect(errors).toEqual([]);
      },
    );
  });

  it('a corrupt saved value is reported and ignored', async () => {
    await withApp(
      openApp({
        initScript: () => {
          if (!sessionStorage.getItem('seeded')) {
            sessionStorage.setItem('seeded', '1');
            localStorage.setItem('pathlab.document', '{"format":"pathlab","version":1,"points":[[0,0],[1,"x"]]}');
          }
        },
      }),
      async ({ page, errors }) => {
        await nextFrames(page);
        expect(await alertText(page)).toMatch(/could not be restored.*points\[1\]\.y is not a finite number/);
        expect((await docOf(page)).points).toEqual([]);
        expect(errors).toEqual([]);
      },
    );
  });
});

describe('export and import', () => {
  it('exported JSON reimports to the same document, as an undoable step', async () => {
    await withApp(openWithPath(), async ({ page, errors }) => {
      const original = await docOf(page);
      const download = await downloadFrom(page, 'Export JSON');
      expect(download.suggestedFilename()).toMatch(/^pathlab-document-\d{4}-\d{2}-\d{2}\.json$/);
      const text = await downloadText(download);
      expect(text).toBe(serialize(original, { pretty: true }));
      expect(parseDocument(text)).toEqual({ ok: true, doc: original });

      await page.getByRole('button', { name: 'Clear', exact: true }).click();
      expect((await docOf(page)).points).toEqual([]);
      await importFile(page, 'pathlab.json', text);
      await page.waitForFunction(() => window.__pathlab!.store.doc.points.length === 5);
      expect(await docOf(page)).toEqual(original);
      expect(await alertText(page)).toMatch(/Opened “pathlab.json”: 5 points/);
      await screenshot(page, 'persistence-imported');
      await page.getByRole('button', { name: 'Undo', exact: true }).click();
      expect((await docOf(page)).points).toEqual([]);

      // The same through a drop on the canvas.
      await dropFile(page, 'dropped.json', text);
      await page.waitForFunction(() => window.__pathlab!.store.doc.points.length === 5);
      expect(await docOf(page)).toEqual(original);
      expect(await cspViolations(page)).toEqual([]);
      expect(errors).toEqual([]);
    });
  });

  it('a bad file shows the alert, names the problem and leaves the path untouched', async () => {
    await withApp(openWithPath(), async ({ page, errors }) => {
      const before = await docJSON(page);
      const canUndo = await page.getByRole('button', { name: 'Undo', exact: true }).isEnabled();
      const many = JSON.stringify({
        format: 'pathlab',
        version: 1,
        points: Array.from({ length: 100_001 }, (_, i) => [i, i]),
      });
      const cases: [string, string | Buffer, RegExp][] = [
        ['notes.json', 'this is not json', /“notes.json” was not opened: Not JSON/],
        ['v3.json', '{"format":"pathlab","version":3,"points":[]}', /Unsupported version 3/],
        ['other.json', '{"format":"svg","version":1,"points":[]}', /format must be "pathlab"/],
        [
          'inf.json',
          '{"format":"pathlab","version":1,"points":[[0,0],[5,1e999]]}',
          /points\[1\]\.y is not a finite number/,
        ],
        [
          'grain.json',
          '{"format":"pathlab","version":1,"points":[],"settings":{"grain":0}}',
          /settings\.grain must be a whole number from 1 to 256/,
        ],
        ['many.json', many, /points has 100001 points; the limit is 100000/],
        [
          'huge.json',
          Buffer.alloc(10 * 1024 * 1024 + 10, 0x20),
          /the file is 10,485,770 bytes, over the 10 MB \(10,485,760-byte\) limit/,
        ],
        ['html.json', '{"format":"<img src=x onerror=alert(1)>","version":1,"points":[]}', /format must be "pathlab"/],
      ];
      for (const [name, content, message] of cases) {
        await importFile(page, name, content);
        await page.waitForFunction((n) => document.querySelector('[role="alert"]')?.textContent.includes(n), name);
        const alert = await alertText(page);
        expect(alert, name).toMatch(message);
        expect(alert, name).toMatch(/Your path is unchanged\.$/);
        expect(await docJSON(page), name).toBe(before);
        expect(await page.getByRole('button', { name: 'Undo', exact: true }).isEnabled()).toBe(canUndo);
      }
      // Imported text is only data: the markup in the file is shown as text, never parsed.
      expect(await page.locator('img[src="x"]').count()).toBe(0);
      await dropFile(page, 'dropped-bad.json', '{"format":"pathlab"');
      await page.waitForFunction(() => document.querySelector('[role="alert"]')?.textContent.includes('dropped-bad'));
      expect(await alertText(page)).toMatch(/“dropped-bad.json” was not opened: Not JSON/);
      expect(await docJSON(page)).toBe(before);
      await screenshot(page, 'persistence-bad-file');
      expect(errors).toEqual([]);
    });
  });

  it('exports an SVG of exact cubic Béziers that the browser reads, and a PNG of the canvas', async () => {
    await withApp(openWithPath(), async ({ page, context, errors }) => {
      const svgDownload = await downloadFrom(page, 'Export SVG');
      expect(svgDownload.suggestedFilename()).toMatch(/^pathlab-path-\d{4}-\d{2}-\d{2}\.svg$/);
      const svg = await downloadText(svgDownload);
      const check = await page.evaluate((text) => {
        const xml = new DOMParser().parseFromString(text, 'image/svg+xml');
        const path = xml.querySelector('#curve path');
        return {
          parseError: xml.querySelector('parsererror') !== null,
          cs: (path?.getAttribute('d')?.match(/C/g) ?? []).length,
          circles: xml.querySelectorAll('#points circle').length,
          polygon: xml.querySelectorAll('#polygon polygon').length,
        };
      }, svg);
      // Closed B-spline through 5 points: 5 segments.
      expect(check).toEqual({ parseError: false, cs: 5, circles: 5, polygon: 1 });

      const png = await downloadFrom(page, 'Export PNG');
      expect(png.suggestedFilename()).toMatch(/^pathlab-picture-\d{4}-\d{2}-\d{2}\.png$/);
      const { readFileSync } = await import('node:fs');
      const bytes = readFileSync(await png.path());
      expect([...bytes.subarray(0, 8)]).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
      const width = bytes.readUInt32BE(16);
      expect(width).toBe(await page.evaluate(() => document.querySelector<HTMLCanvasElement>('#editor')!.width));

      // Look at the SVG as a user would.
      const view = await context.newPage();
      try {
        await view.setContent(`<body style="margin:0;background:#fff">${svg.replace(/^<\?xml[^>]*>/, '')}</body>`);
        await screenshot(view, 'persistence-export-svg');
      } finally {
        await view.close();
      }
      expect(await cspViolations(page)).toEqual([]);
      expect(errors).toEqual([]);
    });
  });
});

describe('share links', () => {
  it('a share link round-trips into a fresh browser, and the hash is then cleared', async () => {
    const { original, link, errors } = await withApp(openWithPath(), async ({ page, context, errors }) => {
      await context.grantPermissions(['clipboard-read', 'clipboard-write']);
      const original = await docOf(page);
      await page.getByRole('button', { name: 'Share link', exact: true }).click();
      const out = page.getByRole('textbox', { name: 'Share URL', exact: true });
      await out.waitFor();
      const link = await out.inputValue();
      expect(link).toMatch(/#doc=z[A-Za-z0-9_-]+$/);
      expect(await alertText(page)).toMatch(/copied to the clipboard/);
      expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(link);
      await screenshot(page, 'persistence-share');
      return { original, link, errors };
    });

    await withApp(openApp({ path: link.slice(link.indexOf('#')), initScript: recordCspViolations }), async (other) => {
      await other.page.waitForFunction(() => window.__pathlab!.store.doc.points.length === 5);
      expect(await docOf(other.page)).toEqual(original);
      expect(await other.page.evaluate(() => window.location.hash)).toBe('');
      expect(await alertText(other.page)).toMatch(/Opened a shared path: 5 points/);
      // Its autosave now holds the shared document, so a reload keeps it.
      await waitForSave(other.page);
      await reloadApp(other.page);
      await nextFrames(other.page);
      expect(await docOf(other.page)).toEqual(original);
      expect(await cspViolations(other.page)).toEqual([]);
      expect([...errors, ...other.errors]).toEqual([]);
    });
  });

  it('without clipboard access the link is still shown to copy', async () => {
    await withApp(
      openWithPath({
        initScript: () => {
          Object.defineProperty(navigator, 'clipboard', {
            value: { writeText: () => Promise.reject(new DOMException('denied', 'NotAllowedError')) },
          });
        },
      }),
      async ({ page, errors }) => {
        await page.getByRole('button', { name: 'Share link', exact: true }).click();
        const out = page.getByRole('textbox', { name: 'Share URL', exact: true });
        await out.waitFor();
        expect(await out.inputValue()).toMatch(/#doc=z/);
        expect(await alertText(page)).toMatch(/Copy the share link from the Share URL box/);
        expect(errors).toEqual([]);
      },
    );
  });

  it('opening a link over saved work is undoable; a bad link keeps the current document', async () => {
    await withApp(openWithPath(), async ({ page, errors }) => {
      const mine = await docJSON(page);
      await waitForSave(page);
      const shared: PathDocument = JSON.parse(mine) as PathDocument;
      const other = { ...shared, points: shared.points.slice(0, 3) };
      const hash = await page.evaluate((text) => {
        const bytes = new TextEncoder().encode(text);
        let bin = '';
        for (const b of bytes) bin += String.fromCharCode(b);
        return `#doc=j${btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '')}`;
      }, serialize(other));
      await page.evaluate((h) => {
        window.location.hash = h;
      }, hash);
      await page.waitForFunction(() => window.__pathlab!.store.doc.points.length === 3);
      expect(await alertText(page)).toMatch(/Undo brings back your previous path/);
      await page.getByRole('button', { name: 'Undo', exact: true }).click();
      expect(await docJSON(page)).toBe(mine);

      await page.evaluate(() => {
        window.location.hash = '#doc=zNotReallyDeflate';
      });
      await page.waitForFunction(() => document.querySelector('[role="alert"]')?.textContent.includes('share link'));
      expect(await alertText(page)).toMatch(/This share link cannot be opened: .*Your path is unchanged\./);
      expect(await docJSON(page)).toBe(mine);
      await screenshot(page, 'persistence-bad-link');
      expect(errors).toEqual([]);
    });
  });

  it('a bad link on first load shows the alert over an empty editor', async () => {
    await withApp(openApp({ path: '#doc=jeyJmb3JtYXQiOiJwYXRobGFiIn0' }), async ({ page, errors }) => {
      await page.waitForFunction(() => document.querySelector('[role="alert"]')?.textContent.includes('share link'));
      expect(await alertText(page)).toMatch(/This share link cannot be opened: version is missing/);
      expect((await docOf(page)).points).toEqual([]);
      expect(errors).toEqual([]);
    });
  });
});

describe('the File section', () => {
  it('sits inside the panel on a phone, every button within the screen', async () => {
    await withApp(openApp({ viewport: { width: 390, height: 844 } }), async ({ page, errors }) => {
      const importButton = page.locator('label').filter({ hasText: /^Import$/ });
      await importButton.scrollIntoViewIfNeeded();
      const panel = (await page.locator('#panel').boundingBox())!;
      for (const name of ['Export JSON', 'Export SVG', 'Export PNG', 'Share link']) {
        const b = (await page.getByRole('button', { name, exact: true }).boundingBox())!;
        expect(b.x, name).toBeGreaterThanOrEqual(panel.x);
        expect(b.x + b.width, name).toBeLessThanOrEqual(Math.min(panel.x + panel.width, 390) + 0.5);
        expect(b.height, name).toBeGreaterThanOrEqual(28);
      }
      await page.getByRole('button', { name: 'Share link', exact: true }).click();
      await page.getByRole('textbox', { name: 'Share URL', exact: true }).waitFor();
      await page.getByRole('textbox', { name: 'Share URL', exact: true }).scrollIntoViewIfNeeded();
      await screenshot(page, 'persistence-phone');
      expect(errors).toEqual([]);
    });
  });
});

describe('content security policy', () => {
  it('the built page carries a CSP without inline script or eval', async () => {
    await withApp(openApp({ initScript: recordCspViolations }), async ({ page, errors }) => {
      const csp = await page.evaluate(
        () => document.querySelector('meta[http-equiv="Content-Security-Policy"]')?.getAttribute('content') ?? '',
      );
      expect(csp).toMatch(/default-src 'self'/);
      expect(csp).toMatch(/script-src 'self'(;|$)/);
      expect(csp).not.toMatch(/unsafe-inline|unsafe-eval/);
      // The policy is enforced: an injected inline script does not run.
      const ran = await page.evaluate(() => {
        const s = document.createElement('script');
        s.textContent = 'window.__inline = true';
        document.body.append(s);
        return (window as unknown as { __inline?: boolean }).__inline === true;
      });
      expect(ran).toBe(false);
      const violations = await cspViolations(page);
      expect(violations).toEqual([expect.stringMatching(/^script-src/)]);
      expect(errors.filter((e) => !/Content Security Policy/.test(e))).toEqual([]);
    });
  });
});
