import { describe, expect, it } from 'vitest';
import { CONTINUITIES } from '../../src/spline/jointContinuity';
import { CONTINUITY_TEXT, factorText, fixed, matrixEntry, subscript, windowLabel } from '../../src/ui/mathFormat';

describe('the math view’s number text', () => {
  it('shows non-finite values as a dash and never "-0"', () => {
    expect(fixed(Number.NaN, 2)).toBe('—');
    expect(fixed(-0.0001, 2)).toBe('0.00');
    expect(matrixEntry(Number.POSITIVE_INFINITY)).toBe('—');
    expect(matrixEntry(-0)).toBe('0');
    expect(matrixEntry(-1e-9)).toBe('0');
  });

  it('writes matrix entries as short decimals that parseFloat reads back to 1e-4', () => {
    expect(matrixEntry(1 / 6)).toBe('0.1667');
    expect(matrixEntry(2 / 3)).toBe('0.6667');
    expect(matrixEntry(-2.5)).toBe('-2.5');
    expect(matrixEntry(1.2)).toBe('1.2');
    for (const v of [1 / 6, -0.5, 2.4, -1 / 6]) expect(Math.abs(parseFloat(matrixEntry(v)) - v)).toBeLessThan(1e-4);
  });

  it('names the factors and subscripts', () => {
    expect(factorText(1)).toBe('');
    expect(factorText(2)).toBe('½');
    expect(factorText(6)).toBe('⅙');
    expect(factorText(12)).toBe('1/12');
    expect(subscript(0)).toBe('₀');
    expect(subscript(105)).toBe('₁₀₅');
  });

  it('says what each window point is', () => {
    expect(windowLabel({ x: 0, y: 0, role: 'point', index: 4 }, 1, 'reflect')).toBe('W₁ = P₄');
    expect(windowLabel({ x: 0, y: 0, role: 'phantom', index: 0 }, 0, 'reflect')).toBe('W₀ phantom 2P₀ − P₁');
    expect(windowLabel({ x: 0, y: 0, role: 'phantom', index: 6 }, 3, 'reflect')).toBe('W₃ phantom 2P₆ − P₅');
    expect(windowLabel({ x: 0, y: 0, role: 'phantom', index: 0 }, 0, 'duplicate')).toBe('W₀ phantom = P₀');
    expect(windowLabel({ x: 0, y: 0, role: 'anchor', index: 3 }, 0, 'reflect')).toBe('W₀ anchor P₃');
    expect(windowLabel({ x: 0, y: 0, role: 'handle', index: 4 }, 1, 'reflect')).toBe('W₁ handle P₄');
    expect(windowLabel({ x: 0, y: 0, role: 'derived', index: -1 }, 2, 'none')).toBe('W₂ from the coefficients');
  });

  it('starts every continuity text with its class', () => {
    expect(CONTINUITIES.map((c) => CONTINUITY_TEXT[c].slice(0, 2))).toEqual(['C²', 'C¹', 'G¹', 'C⁰', 'no']);
  });
});
