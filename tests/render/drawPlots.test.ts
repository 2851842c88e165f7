import { describe, expect, it } from 'vitest';
import { niceCeil, plotLayout, plotRanges, seriesAt } from '../../src/render/drawPlots';
import { expectClose } from '../helpers/close';

describe('plot axis tops', () => {
  it('fall back to 1 for zero, negative and non-finite values', () => {
    expect(niceCeil(0)).toBe(1);
    expect(niceCeil(-5)).toBe(1);
    expect(niceCeil(Number.NaN)).toBe(1);
    expect(niceCeil(Number.POSITIVE_INFINITY)).toBe(1);
  });

  it('round up to 1, 2, 2.5 or 5 times a power of ten, keeping exact ones', () => {
    expect(niceCeil(200)).toBe(200);
    expect(niceCeil(201)).toBe(250);
    expect(niceCeil(0.3)).toBe(0.5);
    expect(niceCeil(7.2)).toBe(10);
    expect(niceCeil(1234)).toBe(2000);
    expect(niceCeil(2400)).toBe(2500);
  });

  it('never fall below the value and stay within 2.5× of it', () => {
    for (let v = 0.013; v < 1e6; v *= 1.37) {
      const top = niceCeil(v);
      expect(top).toBeGreaterThanOrEqual(v * (1 - 1e-12));
      expect(top).toBeLessThanOrEqual(2.5 * v);
    }
  });

  it('leave head-room above the target speed and the fastest sample', () => {
    const series = {
      duration: 2,
      distance: Float64Array.of(0, 100, 400),
      speed: Float64Array.of(100, 290, 100),
      target: 200,
      length: 400,
    };
    expect(plotRanges(series)).toEqual({ distance: 500, speed: 500 });
  });

  it('make room for a second series drawn with the first (the uniform-u car), and ignore a null one', () => {
    const series = {
      duration: 2,
      distance: Float64Array.of(0, 100, 400),
      speed: Float64Array.of(100, 290, 100),
      target: 200,
      length: 400,
    };
    const second = { ...series, distance: Float64Array.of(0, 300, 400), speed: Float64Array.of(50, 700, 50) };
    expect(plotRanges(series, second)).toEqual({ distance: 500, speed: 1000 });
    expect(plotRanges(series, null)).toEqual(plotRanges(series));
  });
});

describe('plot series lookup', () => {
  const v = Float64Array.of(0, 10, 40);

  it('handles empty and single-sample series and a zero duration', () => {
    expect(seriesAt(new Float64Array(0), 1, 0.5)).toBe(0);
    expect(seriesAt(Float64Array.of(7), 1, 0.5)).toBe(7);
    expect(seriesAt(v, 0, 0.5)).toBe(0);
  });

  it('interpolates linearly between uniform sample times and clamps outside [0, duration]', () => {
    expectClose(seriesAt(v, 2, 0), 0);
    expectClose(seriesAt(v, 2, 0.5), 5);
    expectClose(seriesAt(v, 2, 1.5), 25);
    expectClose(seriesAt(v, 2, 2), 40);
    expectClose(seriesAt(v, 2, 3), 40);
    expectClose(seriesAt(v, 2, -1), 0);
    expectClose(seriesAt(v, 2, Number.NaN), 0);
  });
});

describe('plot layout', () => {
  it('stacks distance above speed inside the canvas without overlap', () => {
    for (const [w, h] of [
      [296, 220],
      [500, 300],
      [120, 90],
    ] as const) {
      const { distance, speed } = plotLayout(w, h);
      expect(distance.y + distance.h).toBeLessThan(speed.y);
      expect(speed.y + speed.h).toBeLessThanOrEqual(h);
      expect(distance.x + distance.w).toBeLessThanOrEqual(w);
      expect(distance.h).toBeCloseTo(speed.h, 12);
      expect(distance.w).toBeGreaterThan(0);
    }
  });

  it('keeps a positive size in a canvas too small to hold it', () => {
    const { distance, speed } = plotLayout(0, 0);
    expect(distance.w).toBeGreaterThan(0);
    expect(speed.h).toBeGreaterThan(0);
  });
});
