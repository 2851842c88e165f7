import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { checkNumber, requirement } from '../../src/document/checkNumber';
import { LIMITS } from '../../src/document/types';

describe('checkNumber', () => {
  it('refuses NaN and the infinities, naming what the field accepts', () => {
    const spec = { label: 'Tension', ...LIMITS.tension };
    expect(checkNumber(Number.NaN, spec)).toBe('Tension must be a number from 0 to 2 (got NaN).');
    expect(checkNumber(Infinity, spec)).toBe('Tension must be a number from 0 to 2 (got Infinity).');
    expect(checkNumber(-Infinity, spec)).toBe('Tension must be a number from 0 to 2 (got -Infinity).');
  });

  it('accepts both ends of the range and refuses just past them', () => {
    const spec = { label: 'Density', ...LIMITS.density };
    expect(checkNumber(0, spec)).toBeUndefined();
    expect(checkNumber(64, spec)).toBeUndefined();
    expect(checkNumber(-1, spec)).toBe('Density must be a whole number from 0 to 64 (got -1).');
    expect(checkNumber(65, spec)).toBe('Density must be a whole number from 0 to 64 (got 65).');
  });

  it('refuses fractions only in a whole-number range', () => {
    expect(checkNumber(2.5, { label: 'Grain', ...LIMITS.grain })).toBe(
      'Grain must be a whole number from 1 to 256 (got 2.5).',
    );
    expect(checkNumber(2.5, { label: 'Speed', ...LIMITS.speed })).toBeUndefined();
  });

  it('quotes the value as the user wrote it and appends the unit to the range', () => {
    expect(checkNumber(1e9, { label: 'Target speed', ...LIMITS.speed }, '1e9')).toBe(
      'Target speed must be a number from 1 to 5000 px/s (got 1e9).',
    );
  });

  it('words the requirement the same for every range', () => {
    expect(requirement(LIMITS.grain)).toBe('a whole number from 1 to 256');
    expect(requirement(LIMITS.speed)).toBe('a number from 1 to 5000 px/s');
    expect(requirement(LIMITS.profileFraction)).toBe('a number from 0 to 1');
  });

  it('accepts exactly the values in [min, max], whole where the range asks for it', () => {
    fc.assert(
      fc.property(fc.double({ min: -10, max: 300 }), fc.boolean(), (v, integer) => {
        const ok = checkNumber(v, { label: 'x', min: 1, max: 256, integer }) === undefined;
        return ok === (v >= 1 && v <= 256 && (!integer || Number.isInteger(v)));
      }),
      { seed: 4104, numRuns: 500 },
    );
  });
});
