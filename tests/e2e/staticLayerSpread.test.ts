import { afterAll, describe, expect, it } from 'vitest';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';
import type { Page } from 'playwright-core';
import { closeBrowser, withApp } from './harness';
import { layerSettled, longSerpentine, nextFrames, openEditor } from './editorHelpers';

afterAll(closeBrowser);

/**
 * Loads 60,000 points at density 4 (239,987 markers along the path, so a press draws the point's region
 * live), point 30000 (row 150, column 0) in the middle of the canvas, every redraw of it spread however long
 * it took; resolves once it is drawn.
 */
async function loadLarge(page: Page): Promise<void> {
  await page.evaluate(
    (points) =>
      new Promise<void>((resolve) => {
        const h = window.__pathlab!;
        const stop = h.store.subscribe(() => {
          if (h.store.doc.points.length !== points.length || h.store.pending) return;
          stop();
          resolve();
        });
        h.store.commit({ points, settings: { ...h.store.doc.settings, grain: 8, arcLength: true, density: 4 } });
      }),
    longSerpentine(60_000),
  );
  await page.evaluate(() => {
    const h = window.__pathlab!;
    const p = h.store.doc.points[30_000]!;
    h.state.view = { scale: 1, offsetX: 400 - p.x, offsetY: 300 - p.y };
    h.frameOptions.spreadAfterMs = 0;
    h.requestRender();
  });
  await layerSettled(page);
}

/**
 * From now on, for the frame in hand and each frame drawn: a hash of its pixels, whether the layer's redraw
 * was under way, and the layer's rebuilds (read back with `seenFrames`).
 */
const watchFrames = (page: Page) =>
  page.evaluate(() => {
    const h = window.__pathlab!;
    const el = document.querySelector<HTMLCanvasElement>('canvas[aria-label="Path editor"]')!;
    const hash = () => {
      const data = el.getContext('2d')!.getImageData(0, 0, el.width, el.height).data;
      let x = 0;
      for (let i = 0; i < data.length; i++) x = (Math.imul(x, 31) + data[i]!) | 0;
      return x;
    };
    const seen: [number, boolean, number][] = [[hash(), h.staticPending(), h.staticRebuilds()]];
    (window as unknown as { __seen: typeof seen }).__seen = seen;
    const times = h.frameTimes;
    const push = times.push.bind(times);
    times.push = (...v: number[]) => {
      seen.push([hash(), h.staticPending(), h.staticRebuilds()]);
      return push(...v);
    };
  });
/** Presses point 30000 (in the middle of the canvas) and moves it 12, 9 px in three moves, still held. */
async function dragHeld(page: Page): Promise<void> {
  const box = (await page.getByLabel('Path editor').boundingBox())!;
  await page.mouse.move(box.x + 400, box.y + 300);
  await page.mouse.down();
  for (let k = 1; k <= 3; k++) await page.mouse.move(box.x + 400 + 4 * k, box.y + 300 + 3 * k);
  await nextFrames(page);
}

/**
 * A press and a drag's end redraw the whole layer, as when patching it cannot serve (see the tests of
 * patching below).
 */
const wholeLayer = (page: Page) =>
  page.evaluate(() => {
    window.__pathlab!.frameOptions.patchPress = false;
  });

/** The same view redrawn whole in one frame (a settings commit that changes nothing, spreading turned off). */
async function redrawWhole(page: Page): Promise<void> {
  await page.evaluate(() => {
    const h = window.__pathlab!;
    h.frameOptions.spreadAfterMs = Infinity;
    h.state.view = { ...h.state.view };
    h.store.commit({ ...h.store.doc, settings: { ...h.store.doc.settings } }, { change: { kind: 'settings' } });
  });
  await nextFrames(page);
  expect(await page.evaluate(() => window.__pathlab!.staticPending())).toBe(false);
}

const seenFrames = (page: Page) =>
  page.evaluate(() => (window as unknown as { __seen: [number, boolean, number][] }).__seen);

describe('a slow redraw of a large document is spread over frames', () => {
  it('after a drag, the frames show the picture the drag ended with until the whole layer is redrawn, which is the picture of a full redraw', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      await loadLarge(page);
      await wholeLayer(page);
      await dragHeld(page);
      await watchFrames(page);
      await page.mouse.up();
      await page.waitForFunction(() => window.__pathlab!.model.markerRuns === null, undefined, { timeout: 30_000 });
      await layerSettled(page);
      const seen = await seenFrames(page);
      const [dragged, , rebuilt] = seen[0]!;
      // The release's redraw was spread: its first frames drew no layer of their own, and showed exactly what
      // the drag's last frame showed (the live region drawn into the layer as the frame drew it over).
      const spread = seen.slice(1).filter(([, pending]) => pending);
      expect(spread.length).toBeGreaterThanOrEqual(2);
      for (const [hash, , rebuilds] of spread.slice(0, 2)) {
        expect(rebuilds).toBe(rebuilt);
        expect(hash).toBe(dragged);
      }
      for (const [hash] of spread) expect(hash).toBe(dragged);
      expect(seen.at(-1)![2]).toBeGreaterThan(rebuilt);
      const inSteps = PNG.sync.read(await page.getByLabel('Path editor').screenshot());
      await redrawWhole(page);
      const whole = PNG.sync.read(await page.getByLabel('Path editor').screenshot());
      const { width, height } = whole;
      expect(pixelmatch(inSteps.data, whole.data, null, width, height, { threshold: 0 })).toBe(0);
      expect(errors).toEqual([]);
    });
  }, 120_000);

  it('a press stamps the points in its own task and draws the rest in the next frame, or at once in the frame of a first move', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      await loadLarge(page);
      await wholeLayer(page);
      const box = (await page.getByLabel('Path editor').boundingBox())!;
      await page.mouse.move(box.x + 400, box.y + 300);
      await watchFrames(page);
      await page.mouse.down();
      await layerSettled(page);
      const pressed = await seenFrames(page);
      const r0 = pressed[0]![2];
      // The first frame after the press showed the picture as it was (pending, no rebuild yet); the next
      // one had the layer without the point's region.
      expect(pressed[1]).toEqual([expect.any(Number), true, r0]);
      expect(pressed[2]![1]).toBe(false);
      expect(pressed[2]![2]).toBe(r0 + 1);
      await page.mouse.up();
      await page.waitForFunction(() => window.__pathlab!.model.markerRuns === null, undefined, { timeout: 30_000 });
      await layerSettled(page);
      const held = await page.evaluate(() => window.__pathlab!.store.doc.points[30_000]!);
      await watchFrames(page);
      // Pressed and moved before the frame: that frame draws the whole layer without the point's region, so
      // nothing shows the point where it was.
      await page.evaluate(() => {
        const el = document.querySelector<HTMLCanvasElement>('canvas[aria-label="Path editor"]')!;
        const box = el.getBoundingClientRect();
        const at = (type: string, dx: number) =>
          el.dispatchEvent(
            new PointerEvent(type, {
              bubbles: true,
              pointerId: 1,
              isPrimary: true,
              pointerType: 'mouse',
              button: type === 'pointermove' ? -1 : 0,
              buttons: 1,
              clientX: box.x + 400 + dx,
              clientY: box.y + 300 + dx,
            }),
          );
        at('pointerdown', 0);
        at('pointermove', 8);
      });
      await nextFrames(page);
      const moved = await seenFrames(page);
      expect(await page.evaluate(() => window.__pathlab!.store.doc.points[30_000]!)).not.toEqual(held);
      expect(moved[0]![1]).toBe(false);
      expect(moved[1]![1]).toBe(false);
      expect(moved[1]![2]).toBeGreaterThan(moved[0]![2]);
      expect(errors).toEqual([]);
    });
  }, 120_000);
});

/** The editor canvas's pixels now (after the frame in hand), read in the page as a PNG (an opaque canvas). */
async function canvasPixels(page: Page): Promise<PNG> {
  const url = await page.evaluate(() =>
    document.querySelector<HTMLCanvasElement>('canvas[aria-label="Path editor"]')!.toDataURL('image/png'),
  );
  return PNG.sync.read(Buffer.from(url.slice(url.indexOf(',') + 1), 'base64'));
}

describe('a press on a large document redraws only what leaving its region out changes', () => {
  for (const [name, scale, kind] of [
    ['zoomed in, the curve between the points', 3, 'cardinal'],
    ['zoomed in further, a B-spline beside its polygon', 8, 'b-spline'],
    ['zoomed out, points and markers a few to a pixel', 0.25, 'cardinal'],
  ] as const) {
    it(`in the press's own task, the picture of the whole layer redrawn (${name})`, async () => {
      await withApp(openEditor(), async ({ page, errors }) => {
        await loadLarge(page);
        await page.evaluate(
          ({ scale, kind }) => {
            const h = window.__pathlab!;
            const p = h.store.doc.points[30_100]!;
            h.state.view = { scale, offsetX: 400 - scale * p.x, offsetY: 300 - scale * p.y };
            h.store.commit({ ...h.store.doc, settings: { ...h.store.doc.settings, kind } });
            h.requestRender();
          },
          { scale, kind },
        );
        await layerSettled(page);
        const box = (await page.getByLabel('Path editor').boundingBox())!;
        const pressed: PNG[] = [];
        for (const patch of [true, false]) {
          await page.evaluate((patch) => {
            window.__pathlab!.frameOptions.patchPress = patch;
          }, patch);
          await page.mouse.move(box.x + 400, box.y + 300);
          await watchFrames(page);
          await page.mouse.down();
          await layerSettled(page);
          const seen = await seenFrames(page);
          if (patch) {
            // Redrawn in the press's task: the first frame after it shows the layer without the region.
            expect(seen[1]![1]).toBe(false);
            expect(seen[1]![2]).toBe(seen[0]![2] + 1);
          } else {
            expect(seen[1]![1]).toBe(true);
          }
          expect(await page.evaluate(() => window.__pathlab!.state.selected)).not.toBeNull();
          // Moved away, so that what the layer shows where the point was counts.
          for (let k = 1; k <= 2; k++) await page.mouse.move(box.x + 400 + 9 * k, box.y + 300 + 6 * k);
          await layerSettled(page);
          pressed.push(await canvasPixels(page));
          await page.mouse.up();
          await page.evaluate(() => {
            window.__pathlab!.store.undo();
          });
          await page.waitForFunction(() => window.__pathlab!.model.markerRuns === null, undefined, { timeout: 30_000 });
          await layerSettled(page);
        }
        const [patched, whole] = pressed as [(typeof pressed)[0], (typeof pressed)[0]];
        const { width, height } = patched;
        const a = new Uint8Array(patched.data),
          b = new Uint8Array(whole.data);
        // Around where the point was, what the patch redrew: the same pixels. Elsewhere markers may differ by a
        // quarter-pixel snap (drawMarkers' discs) at a few places: the markers current while a point is moved
        // are placed by a sweep that starts elsewhere when the points hide other runs of them.
        const around = (img: Uint8Array) => {
          const out = new Uint8Array(4 * 160 * 120);
          for (let y = 0; y < 120; y++)
            out.set(img.subarray(4 * ((240 + y) * width + 320), 4 * ((240 + y) * width + 480)), 4 * 160 * y);
          return out;
        };
        expect(pixelmatch(around(a), around(b), null, 160, 120, { threshold: 0.1 })).toBe(0);
        expect(pixelmatch(a, b, null, width, height, { threshold: 0.1 })).toBeLessThanOrEqual(40);
        // Not a blank canvas: the pressed point's selection ring, the points and markers show.
        expect(pixelmatch(a, new Uint8Array(a.length), null, width, height, { threshold: 0.1 })).toBeGreaterThan(1000);
        expect(errors).toEqual([]);
      });
    }, 120_000);
  }
});

describe("a drag's end on a large document redraws the region and the markers only", () => {
  for (const [name, index, dx, dy] of [
    ['a point amid the others', 30_000, 15, 10],
    ['the last point, dragged beyond all the others', 59_999, -15, 10],
  ] as const) {
    it(`in one task, the picture of the whole layer redrawn (${name})`, async () => {
      await withApp(openEditor(), async ({ page, errors }) => {
        await loadLarge(page);
        await page.evaluate((index) => {
          const h = window.__pathlab!;
          const p = h.store.doc.points[index]!;
          h.state.view = { scale: 3, offsetX: 400 - 3 * p.x, offsetY: 300 - 3 * p.y };
          h.requestRender();
        }, index);
        await layerSettled(page);
        const before = await canvasPixels(page);
        const box = (await page.getByLabel('Path editor').boundingBox())!;
        await page.mouse.move(box.x + 400, box.y + 300);
        await page.mouse.down();
        for (let k = 1; k <= 4; k++) await page.mouse.move(box.x + 400 + dx * k, box.y + 300 + dy * k);
        await layerSettled(page);
        await watchFrames(page);
        await page.mouse.up();
        await page.waitForFunction(() => window.__pathlab!.model.markerRuns === null, undefined, { timeout: 30_000 });
        await layerSettled(page);
        const seen = await seenFrames(page);
        // Drawn in one update, no frame of it spread.
        expect(seen.at(-1)![2] - seen[0]![2]).toBe(1);
        for (const [, pending] of seen) expect(pending).toBe(false);
        // Deselected, so that the picture shows the layer alone where the point is.
        await page.evaluate(() => {
          const h = window.__pathlab!;
          h.state.selected = null;
          h.requestRender();
        });
        await nextFrames(page);
        const patched = await canvasPixels(page);
        await redrawWhole(page);
        const whole = await canvasPixels(page);
        const { width, height } = patched;
        // The same picture. At threshold 0 some 200 pixels of markers differ by a quarter-pixel snap (drawMarkers'
        // discs): which markers are left out under the points differs where the region was drawn back in (what the
        // points hide is not worked out again there), and with it which of the markers packed a few to a pixel are
        // drawn; never by more than a few levels.
        expect(pixelmatch(patched.data, whole.data, null, width, height, { threshold: 0.1 })).toBe(0);
        // The point moved: where it was and where it went differ from the picture before the drag.
        expect(pixelmatch(patched.data, before.data, null, width, height, { threshold: 0.1 })).toBeGreaterThan(500);
        expect(errors).toEqual([]);
      });
    }, 120_000);
  }
});

describe('the live region over a spread redraw', () => {
  it('a view changed while a press is being drawn leaves every frame with the points', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      await loadLarge(page);
      await wholeLayer(page);
      // From now on, for the frame in hand and each frame drawn: how many pixels are dark (the points' strokes,
      // which cover the markers at this view).
      await page.evaluate(() => {
        const h = window.__pathlab!;
        const el = document.querySelector<HTMLCanvasElement>('canvas[aria-label="Path editor"]')!;
        const dark = () => {
          const data = el.getContext('2d')!.getImageData(0, 0, el.width, el.height).data;
          let n = 0;
          for (let i = 0; i < data.length; i += 4) if (data[i]! < 120) n++;
          return n;
        };
        const seen = [dark()];
        (window as unknown as { __dark: number[] }).__dark = seen;
        const times = h.frameTimes;
        const push = times.push.bind(times);
        times.push = (...v: number[]) => {
          seen.push(dark());
          return push(...v);
        };
      });
      // A press on point 30000 and, in the same task, the same view as a new record (a wheel, a resize would
      // change it as well): the press's redraw ends for the view it began with, and another follows.
      await page.evaluate(() => {
        const h = window.__pathlab!;
        const el = document.querySelector<HTMLCanvasElement>('canvas[aria-label="Path editor"]')!;
        const box = el.getBoundingClientRect();
        el.dispatchEvent(
          new PointerEvent('pointerdown', {
            bubbles: true,
            pointerId: 1,
            isPrimary: true,
            pointerType: 'mouse',
            button: 0,
            buttons: 1,
            clientX: box.x + 400,
            clientY: box.y + 300,
          }),
        );
        h.state.view = { ...h.state.view };
        h.requestRender();
      });
      await layerSettled(page);
      const seen = await page.evaluate(() => (window as unknown as { __dark: number[] }).__dark);
      expect(seen.length).toBeGreaterThan(3);
      expect(seen[0]).toBeGreaterThan(10_000);
      for (const n of seen) expect(n).toBeGreaterThan(0.9 * seen[0]!);
      expect(errors).toEqual([]);
    });
  }, 120_000);
});

describe('a view changed during a spread redraw', () => {
  it('after a drag, a pan while the layer is redrawn moves the picture the drag ended with', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      await loadLarge(page);
      await wholeLayer(page);
      await dragHeld(page);
      // In the first frame of the release's redraw, the view is panned by 30 CSS px: the next frame shows what
      // that one did, moved by the pan (away from the edges): how many device pixels differ (by more than the
      // selection ring's anti-aliasing at another offset).
      const differ = page.evaluate(
        () =>
          new Promise<number>((resolve) => {
            const h = window.__pathlab!;
            const el = document.querySelector<HTMLCanvasElement>('canvas[aria-label="Path editor"]')!;
            const read = () => el.getContext('2d')!.getImageData(0, 0, el.width, el.height).data;
            const times = h.frameTimes;
            const push = times.push.bind(times);
            let before: Uint8ClampedArray | null = null;
            times.push = (...v: number[]) => {
              if (before === null && h.staticPending()) {
                before = read();
                const view = h.state.view;
                h.state.view = { ...view, offsetX: view.offsetX + 30, offsetY: view.offsetY + 30 };
                h.requestRender();
              } else if (before !== null) {
                times.push = push;
                const was = before;
                const now = read();
                const d = Math.round(30 * (el.width / el.clientWidth));
                let n = 0;
                for (let y = d + 40; y < el.height - 40; y++) {
                  for (let x = d + 40; x < el.width - 40; x++) {
                    const i = 4 * (y * el.width + x);
                    const j = 4 * ((y - d) * el.width + (x - d));
                    const far = (c: number) => Math.abs(now[i + c]! - was[j + c]!) > 24;
                    if (far(0) || far(1) || far(2)) n++;
                  }
                }
                resolve(h.staticPending() ? n : -1);
              }
              return push(...v);
            };
          }),
      );
      await page.mouse.up();
      // -1: the redraw was over by then (nothing tested).
      expect(await differ).toBe(0);
      await layerSettled(page);
      expect(errors).toEqual([]);
    });
  }, 120_000);
});

describe('a size changed during a spread redraw', () => {
  it('a devicePixelRatio change shows the last picture scaled to the new canvas until the layer is redrawn', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      await loadLarge(page);
      // For the frames from the change of devicePixelRatio (1 to 2) until the layer is redrawn, and the first
      // frame after it: how many device pixels are not opaque, and how many are dark in the lower right
      // quarter of the canvas.
      const frames = await page.evaluate(
        () =>
          new Promise<[number, number][]>((resolve) => {
            const h = window.__pathlab!;
            const el = document.querySelector<HTMLCanvasElement>('canvas[aria-label="Path editor"]')!;
            const read = (): [number, number] => {
              const data = el.getContext('2d')!.getImageData(0, 0, el.width, el.height).data;
              let clear = 0;
              let dark = 0;
              for (let y = 0; y < el.height; y++) {
                for (let x = 0; x < el.width; x++) {
                  const i = 4 * (y * el.width + x);
                  if (data[i + 3]! < 255) clear++;
                  else if (2 * x >= el.width && 2 * y >= el.height && data[i]! < 120) dark++;
                }
              }
              return [clear, dark];
            };
            const seen: [number, number][] = [];
            const times = h.frameTimes;
            const push = times.push.bind(times);
            times.push = (...v: number[]) => {
              seen.push(read());
              if (!h.staticPending()) {
                times.push = push;
                resolve(seen);
              }
              return push(...v);
            };
            Object.defineProperty(window, 'devicePixelRatio', { configurable: true, get: () => 2 });
            h.requestRender();
          }),
      );
      expect(frames.length).toBeGreaterThan(2);
      const [, settled] = frames.at(-1)!;
      expect(settled).toBeGreaterThan(10_000);
      for (const [clear, dark] of frames) {
        expect(clear).toBe(0);
        expect(dark).toBeGreaterThan(0.8 * settled);
        expect(dark).toBeLessThan(1.25 * settled);
      }
      expect(errors).toEqual([]);
    });
  }, 120_000);
});

describe('the markers a press on a large document counts as current, worked out ahead in idle time', () => {
  for (const [name, scale] of [
    ['at the scale of one', 1],
    ['zoomed out, the points covering most markers', 0.25],
  ] as const) {
    it(`are those a look at every segment counts (${name})`, async () => {
      await withApp(openEditor(), async ({ page, errors }) => {
        await loadLarge(page);
        await page.evaluate((scale) => {
          const h = window.__pathlab!;
          const p = h.store.doc.points[30_000]!;
          h.state.view = { scale, offsetX: 400 - scale * p.x, offsetY: 300 - scale * p.y };
          h.requestRender();
        }, scale);
        await layerSettled(page);
        // What the idle callbacks have not done yet, done now: the press then refreshes only what it uncovers.
        expect(await page.evaluate(() => window.__pathlab!.model.prepareDeferral(() => true))).toBe(true);
        const box = (await page.getByLabel('Path editor').boundingBox())!;
        await page.mouse.move(box.x + 400, box.y + 300);
        await page.mouse.down();
        await nextFrames(page);
        const { kept, full } = await page.evaluate(() => {
          const h = window.__pathlab!;
          const kept = Array.from(h.model.markerRuns ?? []);
          // The same test again, after none: every segment looked at anew.
          const hidden = h.staticHidden();
          h.model.setHidden(null);
          h.model.setHidden(hidden);
          return { kept, full: Array.from(h.model.markerRuns ?? []) };
        });
        expect(kept.length).toBeGreaterThan(0);
        expect(kept).toEqual(full);
        await page.mouse.up();
        expect(errors).toEqual([]);
      });
    }, 120_000);
  }
});

describe('a document of many samples, drawn for the first time', () => {
  it('waits a frame after it lands, draws its points over two frames and its curve and markers in slices, into the picture one frame draws', async () => {
    await withApp(openEditor(), async ({ page, errors }) => {
      /**
       * Commits 60,100 points anew (with markers at density 4 along the path, or none; of a curve kind, or the
       * one in hand) and returns, frame by frame until its layer is drawn, [pending, rebuilds].
       */
      const landing = (curveSamples: number, { markers = false, kind = '', segments = 30_050 } = {}) =>
        page.evaluate(
          ({ points, curveSamples, markers, kind, segments }) =>
            new Promise<[boolean, number][]>((resolve) => {
              const h = window.__pathlab!;
              h.frameOptions.spreadCurveSamples = curveSamples;
              // Each slice in a frame of its own: the curve in two (of 60,099 segments), the markers in three.
              Object.assign(h.frameOptions.spreadSlice, { ms: -1, segments, markers: 100_000 });
              // Point 30,050, where the curve and the points are cut in two (half its 60,100 points), amid a row
              // in the middle of the canvas.
              const mid = points[30_050]!;
              h.state.view = { scale: 3, offsetX: 400 - 3 * mid.x, offsetY: 300 - 3 * mid.y };
              const seen: [boolean, number][] = [];
              const stop = h.store.subscribe(() => {
                if (h.store.doc.points.length !== points.length || h.store.pending) return;
                stop();
                const rebuilds = h.staticRebuilds();
                const tick = () => {
                  seen.push([h.staticPending(), h.staticRebuilds() - rebuilds]);
                  if (h.staticRebuilds() === rebuilds) requestAnimationFrame(tick);
                  else resolve(seen);
                };
                requestAnimationFrame(tick);
              });
              const settings = h.store.doc.settings;
              const marked = { showMarkers: markers, density: 4, arcLength: true };
              const kinds = kind ? { kind: kind as typeof settings.kind } : {};
              h.store.commit({ points, settings: { ...settings, grain: 8, ...marked, ...kinds } });
            }),
          { points: longSerpentine(60_100), curveSamples, markers, kind, segments },
        );
      const clear = async () => {
        await page.evaluate(() => {
          window.__pathlab!.store.commit({ points: [], settings: window.__pathlab!.store.doc.settings });
        });
        await nextFrames(page);
      };
      /** The picture the spread redraw ended with is the one a redraw in one frame draws, and not blank. */
      const expectOneFrame = async () => {
        await layerSettled(page);
        const spread = await canvasPixels(page);
        // (A document of more samples than spreadCurveSamples is spread whenever it is redrawn.)
        await page.evaluate(() => (window.__pathlab!.frameOptions.spreadCurveSamples = Infinity));
        await redrawWhole(page);
        const whole = await canvasPixels(page);
        const { width, height } = whole;
        expect(pixelmatch(spread.data, whole.data, null, width, height, { threshold: 0 })).toBe(0);
        expect(
          pixelmatch(whole.data, new Uint8Array(whole.data.length), null, width, height, { threshold: 0 }),
        ).toBeGreaterThan(10_000);
      };
      /** `under` frames of a redraw under way, then the one that ends it. */
      const frames = (under: number) => [...Array.from({ length: under }, () => [true, 0]), [false, 1]];
      // 480,793 samples: under the default, the points' two halves, then base and curve, then the markers (none).
      expect(await landing(4_000_000)).toEqual(frames(3));
      await clear();
      // Over 100,000 samples: a frame with the last picture, the points' two halves, the curve's two slices, the
      // markers (none).
      expect(await landing(100_000)).toEqual(frames(5));
      await expectOneFrame();
      await clear();
      // With 240,397 markers over the curve, the markers' three slices too.
      expect(await landing(100_000, { markers: true })).toEqual(frames(7));
      await expectOneFrame();
      await clear();
      // Bézier: 20,033 segments of 60,100 points, in slices of 10,000 (the last reaching the end of the curve,
      // not of the points).
      expect(await landing(100_000, { kind: 'bezier', segments: 10_000 })).toEqual(frames(6));
      await expectOneFrame();
      expect(errors).toEqual([]);
    });
  }, 120_000);
});
