import { describe, expect, it } from 'vitest';
import type { Ctx2D } from '../../src/render/context';
import { drawSprite, loadSprite, spriteReady } from '../../src/render/drawSprite';

/** A context that counts the calls made on it and on what they return (a gradient, say). */
function countingContext(): { ctx: Ctx2D; calls: () => number } {
  let calls = 0;
  const proxy: object = new Proxy(
    {},
    {
      get: () => () => {
        calls++;
        return proxy;
      },
      set: () => true,
    },
  );
  return { ctx: proxy as Ctx2D, calls: () => calls };
}

const POSE = { x: 10, y: 20, angle: 0, mirrored: false, odometer: 0 };

// One file, one module instance: these run in order, before and after the sprites' chunks are loaded.
describe('loadSprite', () => {
  it('has neither sprite before it is loaded', () => {
    expect(spriteReady('car')).toBe(false);
    expect(spriteReady('walker')).toBe(false);
  });

  it('draws nothing for a sprite not loaded yet', () => {
    const { ctx, calls } = countingContext();
    drawSprite(ctx, 'walker', POSE, 1);
    drawSprite(ctx, 'car', POSE, 1);
    expect(calls()).toBe(0);
  });

  it('has the car once its chunk is loaded, and the walker still not', async () => {
    const first = loadSprite('car');
    expect(loadSprite('car')).toBe(first);
    await first;
    expect(spriteReady('car')).toBe(true);
    expect(spriteReady('walker')).toBe(false);
  });

  it('draws the walker once its chunk is loaded, and loading it again is the same promise', async () => {
    const first = loadSprite('walker');
    expect(loadSprite('walker')).toBe(first);
    await first;
    expect(spriteReady('walker')).toBe(true);
    const { ctx, calls } = countingContext();
    drawSprite(ctx, 'walker', POSE, 1);
    expect(calls()).toBeGreaterThan(10);
  });
});
