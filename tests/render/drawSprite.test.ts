import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';
import { SPRITE_ANCHORS } from '../../src/document';
import { carGroundOffset, drawCar } from '../../src/render/car';
import type { Ctx2D } from '../../src/render/context';
import { CAR_SIZE, drawSprite, loadSprite, WALKER_SIZE } from '../../src/render/drawSprite';
import { drawTranslucentSprite } from '../../src/render/drawTranslucentSprite';
import type { SpritePose } from '../../src/motion';
import { drawWalker, MAX_LEAN, walkerLean } from '../../src/render/walker';
import { GROUND_Y } from '../../src/render/walkerGait';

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

beforeAll(async () => {
  // Node has no Path2D; the car builds its outlines in them.
  vi.stubGlobal('Path2D', function Path2D() {
    return recorder([]);
  });
  // The sprites' drawings are chunks loaded on first use (see loadSprite.test.ts for before they are).
  await Promise.all([loadSprite('car'), loadSprite('walker')]);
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
      drawCar(ctx, POSE, { size: CAR_SIZE / 2, anchor: 'path' });
    });
    expect(car.length).toBeGreaterThan(10);
    expect(calls).toEqual([['save'], ...car, ['restore']]);
  });

  it('draws the walker at WALKER_SIZE / scale inside save and restore', () => {
    const calls = callsOf((ctx) => {
      drawSprite(ctx, 'walker', POSE, 0.5);
    });
    const walker = callsOf((ctx) => {
      drawWalker(ctx, POSE, { size: WALKER_SIZE / 0.5, anchor: 'path' });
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

/** The calls up to and including the first `scale(k, k)` into art units: how the sprite's frame is set up. */
function frameCalls(calls: Call[]): Call[] {
  const end = calls.findIndex((c) => c[0] === 'scale' && c[1] === c[2] && c[1] !== -1);
  return calls.slice(0, end);
}

describe('the sprite on the road', () => {
  const upright: SpritePose = { x: 10, y: 20, angle: 0.3, mirrored: false, odometer: 0 };

  it("puts the car's tyres on the path point: the frame is lifted by the tyres' depth below its middle", () => {
    expect(carGroundOffset(CAR_SIZE)).toBeCloseTo((56 * 22) / 100, 12);
    const onPath = frameCalls(
      callsOf((ctx) => {
        drawSprite(ctx, 'car', upright, 1, 'path');
      }),
    );
    const centred = frameCalls(
      callsOf((ctx) => {
        drawSprite(ctx, 'car', upright, 1, 'centre');
      }),
    );
    expect(onPath).toContainEqual(['translate', 10, 20]);
    expect(onPath).toContainEqual(['rotate', 0.3]);
    expect(onPath).toContainEqual(['translate', 0, -carGroundOffset(CAR_SIZE)]);
    expect(centred.some((c) => c[0] === 'translate' && c[1] === 0)).toBe(false);
  });

  it('lifts the car by its screen size whatever the zoom, and keeps turning with the tangent', () => {
    const steep: SpritePose = { ...upright, angle: 1.4 };
    const calls = frameCalls(
      callsOf((ctx) => {
        drawSprite(ctx, 'car', steep, 4, 'path');
      }),
    );
    expect(calls).toContainEqual(['rotate', 1.4]);
    expect(calls).toContainEqual(['translate', 0, -carGroundOffset(CAR_SIZE / 4)]);
  });

  it('stands the walker on his soles, leaning with the slope by at most 25°', () => {
    expect(MAX_LEAN).toBeCloseTo((25 * Math.PI) / 180, 15);
    expect(walkerLean(0.2)).toBe(0.2);
    expect(walkerLean(-0.2)).toBe(-0.2);
    expect(walkerLean(Math.PI / 2)).toBe(MAX_LEAN);
    expect(walkerLean(-Math.PI / 2 - 0.1)).toBe(-MAX_LEAN);
    const vertical: SpritePose = { ...upright, angle: Math.PI / 2 };
    const calls = frameCalls(
      callsOf((ctx) => {
        drawSprite(ctx, 'walker', vertical, 1, 'path');
      }),
    );
    expect(calls).toContainEqual(['rotate', MAX_LEAN]);
    expect(calls).toContainEqual(['translate', 0, -(GROUND_Y * WALKER_SIZE) / 100]);
    expect(calls.some((c) => c[0] === 'rotate' && c[1] === Math.PI / 2)).toBe(false);
  });

  it('still mirrors the walker by direction, and centres him when asked', () => {
    const left: SpritePose = { ...upright, angle: -0.1, mirrored: true };
    const calls = frameCalls(
      callsOf((ctx) => {
        drawSprite(ctx, 'walker', left, 1, 'centre');
      }),
    );
    expect(calls).toContainEqual(['rotate', -0.1]);
    expect(calls).toContainEqual(['scale', -1, 1]);
    expect(calls.some((c) => c[0] === 'translate' && c[1] === 0)).toBe(false);
  });
});

describe('drawTranslucentSprite', () => {
  it('draws what drawSprite draws with the same anchor, inside one more save and restore', () => {
    for (const anchor of SPRITE_ANCHORS) {
      const plain = callsOf((ctx) => {
        drawSprite(ctx, 'car', POSE, 2, anchor);
      });
      const faint = callsOf((ctx) => {
        drawTranslucentSprite(ctx, 'car', POSE, 2, 0.4, anchor);
      });
      expect(faint[0]).toEqual(['save']);
      expect(faint.at(-1)).toEqual(['restore']);
      // Setting globalAlpha (*=) reads it first: the recorder logs the write.
      expect(faint.slice(2, -1)).toEqual(plain);
    }
    const centred = callsOf((ctx) => {
      drawTranslucentSprite(ctx, 'car', POSE, 2, 0.4, 'centre');
    });
    const onPath = callsOf((ctx) => {
      drawTranslucentSprite(ctx, 'car', POSE, 2, 0.4, 'path');
    });
    expect(centred).not.toEqual(onPath);
  });
});
