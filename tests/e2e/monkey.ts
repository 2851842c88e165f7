// The seeded monkey: random user actions (clicks, drags, keys, control changes, undo, redo, ...), and then
// the autosaved document must be valid, equal to the one on screen, and come back after a reload. Run with
// 1,000 actions in npm test (persistence.monkey.test.ts) and 10,000 in npm run test:soak.
import { expect } from 'vitest';
import type { Page } from 'playwright-core';
import { parseDocument } from '../../src/document/schema';
import type { PathDocument } from '../../src/document/types';
import { canvasOrigin, docJSON, nextFrames } from './editorHelpers';
import { openApp, reloadApp, screenshot, withApp } from './harness';
import { cspViolations, recordCspViolations, waitForSave } from './persistenceHelpers';
import { seededRandom } from '../helpers/random';
import { ENDS, SPLINE_KINDS } from '../../src/spline/types';
import { LOOP_MODES, PROFILE_KINDS } from '../../src/motion/types';

type Action = (page: Page) => Promise<void>;

function monkey(random: () => number, box: { width: number; height: number }) {
  const pick = <T>(xs: readonly T[]): T => xs[Math.floor(random() * xs.length)]!;
  const spot = () => ({ x: 10 + random() * (box.width - 20), y: 10 + random() * (box.height - 20) });
  const counts: Record<string, number> = {};

  /** A control point's position on screen, if any (canvas CSS px). */
  const pointOnScreen = (page: Page) =>
    page.evaluate((r) => {
      const h = window.__pathlab!;
      const pts = h.store.doc.points;
      if (!pts.length) return null;
      const p = pts[Math.floor(r * pts.length)]!;
      const v = h.state.view;
      return { x: p.x * v.scale + v.offsetX, y: p.y * v.scale + v.offsetY };
    }, random());

  const enabledThen = async (locator: ReturnType<Page['getByRole']>, act: () => Promise<void>) => {
    if (await locator.isEnabled()) await act();
  };

  const number =
    (name: string, values: () => string): Action =>
    async (page) => {
      const input = page.getByRole('spinbutton', { name, exact: true });
      await enabledThen(input, async () => {
        await input.fill(values());
        await input.press(pick(['Enter', 'Tab']));
      });
    };

  const actions: [string, number, Action][] = [
    [
      'click',
      22,
      async (page) => {
        const o = await canvasOrigin(page);
        const p = spot();
        await page.mouse.click(o.x + p.x, o.y + p.y);
      },
    ],
    [
      'drag',
      14,
      async (page) => {
        const o = await canvasOrigin(page);
        const from = (await pointOnScreen(page)) ?? spot();
        const to = spot();
        await page.mouse.move(o.x + from.x, o.y + from.y);
        await page.mouse.down();
        await page.mouse.move(o.x + (from.x + to.x) / 2, o.y + (from.y + to.y) / 2, { steps: 3 });
        await page.mouse.move(o.x + to.x, o.y + to.y, { steps: 3 });
        await page.mouse.up();
      },
    ],
    [
      'insert',
      4,
      async (page) => {
        const o = await canvasOrigin(page);
        const p = spot();
        if (random() < 0.5) await page.mouse.dblclick(o.x + p.x, o.y + p.y);
        else {
          await page.keyboard.down('Alt');
          await page.mouse.click(o.x + p.x, o.y + p.y);
          await page.keyboard.up('Alt');
        }
      },
    ],
    [
      'key',
      14,
      async (page) => {
        await page.getByLabel('Path editor').focus();
        await page.keyboard.press(
          pick([
            'Delete',
            'Backspace',
            'ArrowLeft',
            'ArrowRight',
            'ArrowUp',
            'Shift+ArrowDown',
            'Control+z',
            'Control+Shift+Z',
            'Escape',
          ]),
        );
      },
    ],
    [
      'undo',
      8,
      async (page) => {
        const b = page.getByRole('button', { name: 'Undo', exact: true });
        await enabledThen(b, () => b.click());
      },
    ],
    [
      'redo',
      5,
      async (page) => {
        const b = page.getByRole('button', { name: 'Redo', exact: true });
        await enabledThen(b, () => b.click());
      },
    ],
    [
      'curve',
      5,
      async (page) => {
        await page.getByRole('combobox', { name: 'Curve', exact: true }).selectOption(pick([...SPLINE_KINDS]));
      },
    ],
    [
      'ends',
      2,
      async (page) => {
        const s = page.getByRole('combobox', { name: 'Ends', exact: true });
        await enabledThen(s, () => s.selectOption(pick([...ENDS])).then(() => undefined));
      },
    ],
    [
      'tension',
      5,
      number('Tension', () => pick([String(Math.round(random() * 40) / 20), String(random() * 2), '-1', '7', ''])),
    ],
    ['grain', 4, number('Grain', () => pick([String(1 + Math.floor(random() * 256)), '0', '999', '2.5']))],
    ['density', 4, number('Density', () => pick([String(Math.floor(random() * 65)), '-3', '100']))],
    ['speed', 2, number('Target speed', () => pick([String(1 + Math.floor(random() * 4999)), '0']))],
    [
      'checkbox',
      5,
      async (page) => {
        const name = pick([
          'Closed',
          'Show control polygon',
          'Show markers',
          'Show curve',
          'Arc-length parameterisation',
        ]);
        const c = page.getByRole('checkbox', { name, exact: true });
        await enabledThen(c, () => c.click());
      },
    ],
    [
      'select',
      2,
      async (page) => {
        const [name, values] = pick([
          ['Motion', [...PROFILE_KINDS]],
          ['Loop', [...LOOP_MODES]],
        ] as const);
        const s = page.getByRole('combobox', { name, exact: true });
        await enabledThen(s, () => s.selectOption(pick(values)).then(() => undefined));
      },
    ],
    [
      'play',
      2,
      async (page) => {
        // Play is disabled while there is no path to drive on: then it is a no-op, as for a user.
        const b = page.getByRole('button', { name: /^(Play|Pause)$/ });
        await enabledThen(b, () => b.click());
      },
    ],
    [
      'wheel',
      3,
      async (page) => {
        const o = await canvasOrigin(page);
        const p = spot();
        await page.mouse.move(o.x + p.x, o.y + p.y);
        await page.mouse.wheel(0, random() < 0.5 ? -120 : 120);
      },
    ],
    [
      'fit',
      2,
      async (page) => {
        await page.getByRole('button', { name: 'Fit', exact: true }).click();
      },
    ],
    [
      'clear',
      1,
      async (page) => {
        await page.getByRole('button', { name: 'Clear', exact: true }).click();
      },
    ],
  ];
  const total = actions.reduce((s, a) => s + a[1], 0);
  const next = (): [string, Action] => {
    let r = random() * total;
    for (const [name, w, act] of actions) {
      r -= w;
      if (r < 0) return [name, act];
    }
    return [actions[0]![0], actions[0]![2]];
  };
  return { next, counts };
}

/**
 * Opens the app, runs `count` random actions drawn from `seed`, and asserts no page error after any of
 * them, a saved document equal to the one on screen that a reload brings back, and no CSP violation.
 * Screenshots are saved as `<label>-end` and `<label>-reloaded`.
 */
export async function runMonkey(count: number, seed: number, label: string): Promise<void> {
  await withApp(openApp({ initScript: recordCspViolations }), async ({ page, errors }) => {
    const canvas = page.getByLabel('Path editor');
    await canvas.waitFor();
    const box = (await canvas.boundingBox())!;
    const { next, counts } = monkey(seededRandom(seed), box);
    for (let i = 0; i < count; i++) {
      const [name, act] = next();
      counts[name] = (counts[name] ?? 0) + 1;
      try {
        await act(page);
      } catch (e) {
        throw new Error(`action ${i} (${name}) failed: ${e instanceof Error ? e.message : String(e)}`, { cause: e });
      }
      if (errors.length) throw new Error(`after action ${i} (${name}): ${errors.join('\n')}`);
      if ((i + 1) % 1000 === 0 && i + 1 < count) console.log(`${label}: ${i + 1} actions, no page error`);
    }
    // Stop playback so the document is still while it is compared.
    const pause = page.getByRole('button', { name: 'Pause', exact: true });
    if (await pause.count()) await pause.click();
    await nextFrames(page);
    await screenshot(page, `${label}-end`);
    console.log(`${label}: ${JSON.stringify(counts)}`);

    const onScreen = JSON.parse(await docJSON(page)) as PathDocument;
    const saved = parseDocument(await waitForSave(page));
    expect(saved).toEqual({ ok: true, doc: onScreen });
    await reloadApp(page);
    await nextFrames(page);
    expect(JSON.parse(await docJSON(page))).toEqual(onScreen);
    await screenshot(page, `${label}-reloaded`);
    expect(await cspViolations(page)).toEqual([]);
    expect(errors).toEqual([]);
  });
}
