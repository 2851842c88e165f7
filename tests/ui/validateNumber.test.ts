import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { LIMITS } from '../../src/document/types';
import type { NumberSpec } from '../../src/document/checkNumber';
import { orderMessage, validateNumber } from '../../src/ui/validateNumber';

const TENSION: NumberSpec = { label: 'Tension', ...LIMITS.tension };
const GRAIN: NumberSpec = { label: 'Grain', ...LIMITS.grain, integer: true };
const SPEED: NumberSpec = { label: 'Target speed', ...LIMITS.speed, unit: 'px/s' };

function message(raw: string, spec: NumberSpec, badInput = false): string {
  const r = validateNumber(raw, spec, badInput);
  if (r.ok) throw new Error(`expected "${raw}" to be rejected, got ${r.value}`);
  return r.message;
}

describe('validateNumber', () => {
  it('rejects an empty field, naming the field and the range', () => {
    expect(message('', TENSION)).toBe('Tension is empty: enter a number from 0 to 2.');
    expect(message('   ', GRAIN)).toBe('Grain is empty: enter a whole number from 1 to 256.');
  });

  it('rejects text the browser refused (badInput) even though its value reads as empty', () => {
    expect(message('', TENSION, true)).toBe('Tension must be a number from 0 to 2.');
  });

  it('rejects text that is not a plain decimal', () => {
    for (const raw of ['abc', '1..2', '0x10', 'Infinity', 'NaN', '1,5', '--1', '1e']) {
      expect(message(raw, TENSION)).toBe('Tension must be a number from 0 to 2.');
    }
  });

  it('rejects values outside the range, quoting what was typed and the unit', () => {
    expect(message('5', TENSION)).toBe('Tension must be a number from 0 to 2 (got 5).');
    expect(message('-0.05', TENSION)).toBe('Tension must be a number from 0 to 2 (got -0.05).');
    expect(message('0', SPEED)).toBe('Target speed must be a number from 1 to 5000 px/s (got 0).');
    expect(message('1e9', SPEED)).toContain('(got 1e9)');
  });

  it('rejects fractions in a whole-number field', () => {
    expect(message('2.5', GRAIN)).toBe('Grain must be a whole number from 1 to 256 (got 2.5).');
  });

  it('accepts both ends of the range and trims spaces', () => {
    expect(validateNumber('0', TENSION)).toEqual({ ok: true, value: 0 });
    expect(validateNumber(' 2 ', TENSION)).toEqual({ ok: true, value: 2 });
    expect(validateNumber('256', GRAIN)).toEqual({ ok: true, value: 256 });
    expect(validateNumber('.5', TENSION)).toEqual({ ok: true, value: 0.5 });
    expect(validateNumber('2.', TENSION)).toEqual({ ok: true, value: 2 });
    expect(validateNumber('1e2', SPEED)).toEqual({ ok: true, value: 100 });
  });

  it('turns -0 into 0', () => {
    const r = validateNumber('-0', TENSION);
    expect(r.ok && Object.is(r.value, 0)).toBe(true);
  });

  it('accepts every in-range number as printed, and returns it exactly', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 2, noNaN: true }), (v) => {
        const r = validateNumber(String(v), TENSION);
        return r.ok && r.value === (v === 0 ? 0 : v);
      }),
      { seed: 4101, numRuns: 500 },
    );
  });

  it('rejects every finite number outside the range with a message naming field and range', () => {
    const outside = fc.oneof(
      fc.double({ min: -1e12, max: 0, noNaN: true, maxExcluded: true }).filter((v) => v < 0),
      fc.double({ min: 2, max: 1e12, noNaN: true, minExcluded: true }),
    );
    fc.assert(
      fc.property(outside, (v) => {
        const r = validateNumber(String(v), TENSION);
        return !r.ok && r.message.startsWith('Tension ') && r.message.includes('from 0 to 2');
      }),
      { seed: 4102, numRuns: 500 },
    );
  });

  it('accepts exactly the integers in a whole-number range', () => {
    fc.assert(
      fc.property(fc.integer({ min: -300, max: 600 }), (n) => {
        const r = validateNumber(String(n), GRAIN);
        return r.ok === (n >= 1 && n <= 256);
      }),
      { seed: 4103, numRuns: 500 },
    );
  });
});

describe('orderMessage', () => {
  it('accepts equal and ordered values', () => {
    expect(orderMessage('k1', 0.5, 'k2', 0.5)).toBeUndefined();
    expect(orderMessage('t1', 0, 't2', 1)).toBeUndefined();
  });

  it('names both fields when the low one exceeds the high one', () => {
    expect(orderMessage('k1', 0.8, 'k2', 0.75)).toBe(
      'k1 must not be greater than k2: choose k1 ≤ k2 (now 0.8 > 0.75).',
    );
  });
});
