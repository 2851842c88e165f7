import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';
import { drawCar } from '../../src/render/car';
import type { Ctx2D } from '../../src/render/context';
import { CAR_SIZE, drawSprite, WALKER_SIZE } from '../../src/render/drawSprite';
import type { SpritePose } from '../../src/motion';
import { drawWalker } from '../../src/render/walker';

type Call = readonly unknown[];

/** A 2D context (or Path2D) that records every method call and property write, in order, as plain data. */
function recorder(log: Call[]): object {
  const target = {};
  return new Proxy(target, {
    get(_, name) {
      return (...args: unknown[]) => {
        log.push([String(name), ...args.map((a) => (typeof a === 'object' && a !== null ? 'object' : a))]);
        return recorder([]);
      };
    },
    set(_, name, value) {
      log.push(['set', String(name), typeof value === 'object' ? 'object' : value]);
      return true;
    },
  });
}

/** What `draw` does to a fresh recording context. */
function callsOf(draw: (ctx: Ctx2D) => void): Call[] {
  const log: Call[] = [];
  draw(recorder(log) as Ctx2D);
  return log;
}

const POSE: SpritePose = { x: 120, y: 80, angle: 0.4, mirrored: true, odometer: 37 };

beforeAll(() => {
  // Node has no Path2D; the car builds its outlines in them.
  vi.stubGlobal('Path2D', function Path2D() {
    return recorder([]);
  });
});

afterAll(() => {
  vi.unstubAllGlobals();
});

describe('drawSprite', () => {
  it('sizes the car 56 CSS px long and the walker 46 CSS px tall', () => {
    expect(CAR_SIZE).toBe(56);
    expect(WALKER_SIZE).toBe(46);
  });

  it('draws the car at CAR_SIZE / scale inside save and restore', () => {
    const calls = callsOf((ctx) => {
      drawSprite(ctx, 'car', POSE, 2);
    });
    const car = callsOf((ctx) => {
      drawCar(ctx, POSE, { size: CAR_SIZE / 2 });
    });
    expect(car.length).toBeGreaterThan(10);
    expect(calls).toEqual([['save'], ...car, ['restore']]);
  });

  it('draws the walker at WALKER_SIZE / scale inside save and restore', () => {
    const calls = callsOf((ctx) => {
      drawSprite(ctx, 'walker', POSE, 0.5);
    });
    const walker = callsOf((ctx) => {
      drawWalker(ctx, POSE, { size: WALKER_SIZE / 0.5 });
    });
    expect(walker.length).toBeGreaterThan(10);
    expect(calls).toEqual([['save'], ...walker, ['restore']]);
  });

  it('draws a different picture for each kind', () => {
    const car = callsOf((ctx) => {
      drawSprite(ctx, 'car', POSE, 1);
    });
    const walker = callsOf((ctx) => {
      drawSprite(ctx, 'walker', POSE, 1);
    });
    expect(car).not.toEqual(walker);
  });
});
