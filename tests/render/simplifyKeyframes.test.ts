import { describe, expect, it } from 'vitest';
import { simplifyKeyframes } from '../../src/render/simplifyKeyframes';

/** Linear interpolation of the kept samples at sample k. */
function interpolate(t: number[], v: number[], kept: number[], k: number): number {
  let j = 1;
  while (kept[j]! < k) j++;
  const a = kept[j - 1]!;
  const b = kept[j]!;
  return v[a]! + ((v[b]! - v[a]!) * (t[k]! - t[a]!)) / (t[b]! - t[a]!);
}

describe('simplifyKeyframes', () => {
  it('keeps nothing of nothing, the one sample of one, both of two', () => {
    expect(simplifyKeyframes([], [], 0.1)).toEqual([]);
    expect(simplifyKeyframes([0], [5], 0.1)).toEqual([0]);
    expect(simplifyKeyframes([0, 1], [5, 7], 0.1)).toEqual([0, 1]);
  });

  it('a straight line needs only its ends', () => {
    const t = Array.from({ length: 100 }, (_, i) => i / 10);
    expect(
      simplifyKeyframes(
        t,
        t.map((x) => 3 * x + 1),
        1e-9,
      ),
    ).toEqual([0, 99]);
  });

  it('a curve keeps every sample within the tolerance, and fewer samples for a looser one', () => {
    const t = Array.from({ length: 400 }, (_, i) => i / 100);
    const v = t.map((x) => 100 * Math.sin(x));
    const tight = simplifyKeyframes(t, v, 0.25);
    const loose = simplifyKeyframes(t, v, 2);
    for (const kept of [tight, loose]) {
      expect(kept[0]).toBe(0);
      expect(kept[kept.length - 1]).toBe(399);
    }
    for (let k = 0; k < t.length; k++) expect(Math.abs(interpolate(t, v, tight, k) - v[k]!)).toBeLessThanOrEqual(0.25);
    expect(loose.length).toBeLessThan(tight.length);
    expect(tight.length).toBeLessThan(100);
  });
});
