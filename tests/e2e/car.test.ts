import { afterAll, describe, expect, it } from 'vitest';
import { closeBrowser, openApp, reloadApp, withApp } from './harness';
import { U_TURN, WAVE, loadPath, openAppWithClock, readout, readoutText, run, setPlaying, sprite } from './carHelpers';
import { waitForSave } from './persistenceHelpers';

afterAll(closeBrowser);

describe('the car drives along the path', () => {
  it('playing makes Distance grow', async () => {
    await withApp(openAppWithClock(), async ({ page, errors }) => {
      await loadPath(page, WAVE, { loop: 'once', speed: 200 });
      await page.getByRole('button', { name: 'Restart', exact: true }).click();
      await setPlaying(page, true);
      await run(page, 1000);
      const d1 = await readout(page, 'Distance');
      await run(page, 1000);
      const d2 = await readout(page, 'Distance');
      // 200 px/s, uniform: about 200 px per second of play.
      expect(d1).toBeGreaterThan(150);
      expect(d2).toBeGreaterThan(d1 + 150);
      expect(errors).toEqual([]);
    });
  });

  it('with the uniform profile the measured Speed stays within 1% of Target speed', async () => {
    await withApp(openAppWithClock(), async ({ page, errors }) => {
      await loadPath(page, WAVE, { loop: 'loop', speed: 200, profile: { kind: 'uniform' }, arcLength: true });
      await setPlaying(page, true);
      await run(page, 500); // fill the 250 ms measuring window
      const speeds: number[] = [];
      for (let k = 0; k < 20; k++) {
        await run(page, 150);
        speeds.push(await readout(page, 'Speed'));
      }
      for (const v of speeds) expect(Math.abs(v - 200)).toBeLessThanOrEqual(2);
      expect(errors).toEqual([]);
    });
  });

  it('with arc-length parameterisation off the measured Speed varies with the segment lengths', async () => {
    await withApp(openAppWithClock(), async ({ page, errors }) => {
      const uneven = [
        { x: 100, y: 300 },
        { x: 140, y: 300 },
        { x: 700, y: 320 },
        { x: 740, y: 330 },
      ];
      await loadPath(page, uneven, { loop: 'loop', speed: 200, profile: { kind: 'uniform' }, arcLength: false });
      await setPlaying(page, true);
      await run(page, 300);
      const speeds: number[] = [];
      for (let k = 0; k < 30; k++) {
        await run(page, 100);
        speeds.push(await readout(page, 'Speed'));
      }
      expect(Math.max(...speeds) / Math.min(...speeds)).toBeGreaterThan(2);
      expect(errors).toEqual([]);
    });
  });

  it('with the accelerate profile the measured Speed rises through the traversal', async () => {
    await withApp(openAppWithClock(), async ({ page, errors }) => {
      await loadPath(page, WAVE, { loop: 'once', speed: 200, profile: { kind: 'accelerate' } });
      await page.getByRole('button', { name: 'Restart', exact: true }).click();
      await setPlaying(page, true);
      const length = await readout(page, 'Path length');
      const duration = (length / 200) * 1000;
      const speeds: number[] = [];
      let elapsed = 0;
      for (const f of [0.15, 0.35, 0.55, 0.75, 0.95]) {
        await run(page, f * duration - elapsed, 100);
        elapsed = f * duration;
        speeds.push(await readout(page, 'Speed'));
      }
      for (let k = 1; k < speeds.length; k++) expect(speeds[k]!).toBeGreaterThan(speeds[k - 1]! + 10);
      // speed ∝ sin(πu/2) with an average of 200: near the end it approaches π/2 · 200 ≈ 314 px/s.
      expect(speeds[4]!).toBeGreaterThan(280);
      expect(errors).toEqual([]);
    });
  });

  it('on a path that runs right and then left, Heading says "mirrored" only on the leftward part', async () => {
    await withApp(openAppWithClock(), async ({ page, errors }) => {
      await loadPath(page, U_TURN, { loop: 'once', speed: 300 });
      await page.getByRole('button', { name: 'Restart', exact: true }).click();
      await setPlaying(page, true);
      const length = await readout(page, 'Path length');
      let right = 0;
      let left = 0;
      for (let t = 0; t < (length / 300) * 1000 - 100; t += 100) {
        await run(page, 100);
        const text = await readoutText(page, 'Heading');
        const heading = parseFloat(text);
        const mirrored = text.includes('mirrored');
        const s = await sprite(page);
        expect(s.mirrored).toBe(mirrored);
        if (Math.abs(heading) <= 80) expect(mirrored, `heading ${text}`).toBe(false);
        if (Math.abs(heading) >= 100) expect(mirrored, `heading ${text}`).toBe(true);
        // The top run (y = 200) heads right, the bottom run (y = 400) heads left.
        if (s.y < 250) {
          expect(mirrored).toBe(false);
          right++;
        }
        if (s.y > 380) {
          expect(mirrored).toBe(true);
          left++;
        }
      }
      expect(right).toBeGreaterThan(3);
      expect(left).toBeGreaterThan(3);
      expect(errors).toEqual([]);
    });
  });

  it('Clear while playing stops the car; the next Play starts it at the start of the new path', async () => {
    await withApp(openAppWithClock(), async ({ page, errors }) => {
      const canvas = page.getByLabel('Path editor');
      const c = (await canvas.boundingBox())!;
      for (const [x, y] of [
        [120, 300],
        [260, 180],
        [400, 360],
        [540, 200],
      ] as const)
        await page.mouse.click(c.x + x, c.y + y);
      await setPlaying(page, true);
      await run(page, 1000);
      expect(await readout(page, 'Distance')).toBeGreaterThan(0);
      await page.getByRole('button', { name: 'Clear', exact: true }).click();
      await run(page, 100);
      await page.getByRole('button', { name: 'Play', exact: true }).waitFor({ timeout: 5000 });
      for (const [x, y] of [
        [200, 200],
        [350, 260],
        [500, 200],
      ] as const)
        await page.mouse.click(c.x + x, c.y + y);
      await run(page, 1000);
      // Still paused: nothing drives, nothing shows.
      expect(await page.getByRole('button', { name: 'Play', exact: true }).count()).toBe(1);
      expect(await readout(page, 'Distance')).toBe(0);
      await setPlaying(page, true);
      await run(page, 200);
      const d = await readout(page, 'Distance');
      // 200 px/s by default: about 40 px in, from the start of the new path, not where the old clock got to.
      expect(d).toBeGreaterThan(0);
      expect(d).toBeLessThan(80);
      const at = await sprite(page);
      const first = await page.evaluate(() => window.__pathlab!.store.doc.points[0]!);
      expect(Math.hypot(at.x - first.x, at.y - first.y)).toBeLessThanOrEqual(at.distance + 1e-6);
      expect(errors).toEqual([]);
    });
  });

  it('Pause stops the car and its measured speed', async () => {
    await withApp(openAppWithClock(), async ({ page, errors }) => {
      await loadPath(page, WAVE, { loop: 'loop', speed: 200 });
      await setPlaying(page, true);
      await run(page, 1000);
      await setPlaying(page, false);
      const d = await readout(page, 'Distance');
      const at = await sprite(page);
      await run(page, 2000);
      expect(await readout(page, 'Distance')).toBe(d);
      expect(await sprite(page)).toEqual(at);
      expect(await readout(page, 'Speed')).toBe(0);
      // Play again: it moves on from where it stopped.
      await setPlaying(page, true);
      await run(page, 200);
      const d2 = await readout(page, 'Distance');
      expect(d2).toBeGreaterThan(d);
      expect(d2).toBeLessThan(d + 60);
      expect(errors).toEqual([]);
    });
  });

  it('changing Target speed while playing moves the car on from where it was', async () => {
    await withApp(openAppWithClock(), async ({ page, errors }) => {
      await loadPath(page, WAVE, { loop: 'once', speed: 100 });
      await page.getByRole('button', { name: 'Restart', exact: true }).click();
      await setPlaying(page, true);
      await run(page, 3000);
      const before = await readout(page, 'Distance');
      expect(before).toBeGreaterThan(250);
      const input = page.getByRole('spinbutton', { name: 'Target speed', exact: true });
      await input.fill('300');
      await input.press('Enter');
      await run(page, 100);
      const after = await readout(page, 'Distance');
      // 100 ms at 300 px/s is 30 px: on from where it was, no jump back to the start nor ahead.
      expect(after).toBeGreaterThanOrEqual(before);
      expect(after).toBeLessThan(before + 45);
      await run(page, 1000);
      const later = await readout(page, 'Distance');
      expect(later - after).toBeGreaterThan(250);
      expect(later - after).toBeLessThan(350);
      expect(errors).toEqual([]);
    });
  });

  it('pauses while the tab is hidden and does not jump on return', async () => {
    await withApp(openAppWithClock(), async ({ page, errors }) => {
      await loadPath(page, WAVE, { loop: 'loop', speed: 200 });
      await setPlaying(page, true);
      await run(page, 1000);
      const setHidden = (hidden: boolean) =>
        page.evaluate((h) => {
          Object.defineProperty(document, 'hidden', { configurable: true, get: () => h });
          Object.defineProperty(document, 'visibilityState', {
            configurable: true,
            get: () => (h ? 'hidden' : 'visible'),
          });
          document.dispatchEvent(new Event('visibilitychange'));
        }, hidden);
      await setHidden(true);
      const d = await readout(page, 'Distance');
      await run(page, 5000);
      expect(await readout(page, 'Distance')).toBeLessThan(d + 5);
      await setHidden(false);
      await run(page, 100);
      const back = await readout(page, 'Distance');
      expect(back).toBeGreaterThan(d);
      expect(back).toBeLessThan(d + 40);
      await expect(page.getByRole('button', { name: 'Pause', exact: true }).count()).resolves.toBe(1);
      expect(errors).toEqual([]);
    });
  });

  it('a path restored on load waits for Play, as a first visit and a path being drawn do', async () => {
    await withApp(openApp(), async ({ page, errors }) => {
      await loadPath(page, WAVE);
      await page.waitForTimeout(300);
      await expect(page.getByRole('button', { name: 'Play', exact: true }).count()).resolves.toBe(1);
      expect(await readout(page, 'Distance')).toBe(0);
      await waitForSave(page);
      await reloadApp(page);
      await page.waitForFunction(() => window.__pathlab!.store.doc.points.length === 5);
      await page.waitForTimeout(400);
      await expect(page.getByRole('button', { name: 'Play', exact: true }).count()).resolves.toBe(1);
      expect(await readout(page, 'Distance')).toBe(0);
      await setPlaying(page, true);
      await page.waitForTimeout(400);
      expect(await readout(page, 'Distance')).toBeGreaterThan(0);
      expect(errors).toEqual([]);
    });
  });

  it('starts paused when the user prefers reduced motion, even with a restored path', async () => {
    await withApp(openApp({ reducedMotion: 'reduce' }), async ({ page, errors }) => {
      await loadPath(page, WAVE);
      await waitForSave(page);
      await reloadApp(page);
      await page.getByLabel('Path editor').waitFor();
      await page.waitForFunction(() => window.__pathlab!.store.doc.points.length === 5);
      await page.waitForTimeout(400);
      await expect(page.getByRole('button', { name: 'Play', exact: true }).count()).resolves.toBe(1);
      expect(await readout(page, 'Distance')).toBe(0);
      expect(errors).toEqual([]);
    });
  });

  it('10 minutes of playback in every mode never produce NaN in any readout', { timeout: 240_000 }, async () => {
    await withApp(openAppWithClock(), async ({ page, errors }) => {
      await loadPath(page, U_TURN, { loop: 'ping-pong', speed: 400, profile: { kind: 'ease-in-out' } });
      await setPlaying(page, true);
      const names = [
        'Path length',
        'Samples',
        'Interpolation time',
        'Parameterisation time',
        'Distance',
        'Speed',
        'Heading',
      ];
      const changes: Parameters<typeof loadPath>[2][] = [
        { loop: 'loop', profile: { kind: 'sine-pieces', k1: 0.2, k2: 0.8 } },
        { arcLength: false, profile: { kind: 'parabolic', t1: 0.3, t2: 0.6 } },
        { loop: 'once', speed: 1500 },
        { loop: 'ping-pong', arcLength: true, sprite: 'walker', profile: { kind: 'decelerate' } },
        { closed: true, loop: 'loop', profile: { kind: 'accelerate' } },
      ];
      for (let minute = 0; minute < 10; minute++) {
        const change = changes[minute % changes.length]!;
        if (minute > 0) await loadPath(page, U_TURN, change);
        if ((await page.getByRole('button', { name: 'Play', exact: true }).count()) > 0) await setPlaying(page, true);
        await run(page, 60_000, 10_000);
        for (const name of names) {
          const text = await readoutText(page, name);
          expect(text, `${name} after minute ${minute + 1}`).toMatch(/^-?\d/);
          expect(text).not.toMatch(/NaN|—|Infinity/);
        }
      }
      expect(errors).toEqual([]);
    });
  });
});
