import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { expectClose } from '../helpers/close';
import {
  formatCount,
  formatHeading,
  formatLength,
  formatMs,
  formatPathLength,
  formatSpeed,
  wrapDegrees,
} from '../../src/ui/formatReadout';

describe('readout formats', () => {
  it('show a dash for values that are not finite', () => {
    for (const f of [formatLength, formatPathLength, formatCount, formatMs, formatSpeed]) {
      expect(f(Number.NaN)).toBe('—');
      expect(f(Number.POSITIVE_INFINITY)).toBe('—');
    }
    expect(formatHeading(Number.NaN, false)).toBe('—');
    expect(formatHeading(Number.NaN, true)).toBe('— mirrored');
  });

  it('show zero without a minus sign', () => {
    expect(formatLength(-0.01)).toBe('0.0 px');
    expect(formatPathLength(-0.0001)).toBe('0.000 px');
    expect(formatMs(-0.001)).toBe('0.00 ms');
    expect(formatSpeed(-0)).toBe('0.0 px/s');
    expect(formatHeading(-0.3, false)).toBe('0°');
  });

  it('give the path length three decimals, other lengths one, times two, speeds one and counts none', () => {
    expect(formatPathLength(1234.5678)).toBe('1234.568 px');
    expect(formatPathLength(0.0004)).toBe('0.000 px');
    expect(formatLength(1234.54)).toBe('1234.5 px');
    expect(formatMs(0.1234)).toBe('0.12 ms');
    expect(formatMs(12)).toBe('12.00 ms');
    expect(formatSpeed(200)).toBe('200.0 px/s');
    expect(formatCount(1024)).toBe('1024');
    expect(formatCount(7.6)).toBe('8');
  });

  it('wrap headings into (−180, 180] and say "mirrored" while mirrored', () => {
    expect(formatHeading(-45, true)).toBe('-45° mirrored');
    expect(formatHeading(315, false)).toBe('-45°');
    expect(formatHeading(-180, false)).toBe('180°');
    expect(formatHeading(540, true)).toBe('180° mirrored');
    expect(formatHeading(-179.6, false)).toBe('180°');
  });

  it('wrapDegrees keeps the direction and lands in (−180, 180]', () => {
    fc.assert(
      fc.property(fc.double({ min: -1e6, max: 1e6, noNaN: true }), (deg) => {
        const w = wrapDegrees(deg);
        expect(w).toBeGreaterThan(-180);
        expect(w).toBeLessThanOrEqual(180);
        const turns = (deg - w) / 360;
        expectClose(turns, Math.round(turns), 1e-9, 'whole turns');
      }),
      { seed: 4201, numRuns: 500 },
    );
  });

  it('start with their number, which parseFloat reads back to the shown precision', () => {
    fc.assert(
      fc.property(fc.double({ min: -1e6, max: 1e6, noNaN: true }), (v) => {
        expectClose(parseFloat(formatLength(v)), v, 0.05 / Math.max(1, Math.abs(v)) + 1e-12, 'length');
        expectClose(parseFloat(formatPathLength(v)), v, 0.0005 / Math.max(1, Math.abs(v)) + 1e-12, 'path length');
        expectClose(parseFloat(formatSpeed(v)), v, 0.05 / Math.max(1, Math.abs(v)) + 1e-12, 'speed');
        expectClose(parseFloat(formatMs(v)), v, 0.005 / Math.max(1, Math.abs(v)) + 1e-12, 'ms');
        const h = parseFloat(formatHeading(v, v > 0));
        expect(Math.abs(h - wrapDegrees(v)) <= 0.5 || Math.abs(Math.abs(h - wrapDegrees(v)) - 360) <= 0.5).toBe(true);
      }),
      { seed: 4202, numRuns: 500 },
    );
  });
});
