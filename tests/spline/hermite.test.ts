import { describe, expect, it } from 'vitest';
import { writeHermite } from '../../src/spline/hermite';

/** a u³ + b u² + c u + d and its derivative from out[o … o+3]. */
const at = (k: Float64Array, o: number, u: number): [number, number] => [
  ((k[o]! * u + k[o + 1]!) * u + k[o + 2]!) * u + k[o + 3]!,
  (3 * k[o]! * u + 2 * k[o + 1]!) * u + k[o + 2]!,
];

describe('writeHermite', () => {
  it('writes a = 2p1 − 2p2 + m1 + m2, b = −3p1 + 3p2 − 2m1 − m2, c = m1, d = p1 (worked values)', () => {
    const out = new Float64Array(4);
    writeHermite(out, 0, 1, 4, 2, -3);
    // a = 2 − 8 + 2 − 3 = −7, b = −3 + 12 − 4 + 3 = 8.
    expect(Array.from(out)).toEqual([-7, 8, 2, 1]);
  });

  it('starts at p1 with slope m1 and ends at p2 with slope m2, written at the offset given', () => {
    const out = new Float64Array(9).fill(99);
    writeHermite(out, 3, -2.5, 7, 0.75, 11);
    expect(at(out, 3, 0)).toEqual([-2.5, 0.75]);
    const [end, slope] = at(out, 3, 1);
    expect(end).toBeCloseTo(7, 12);
    expect(slope).toBeCloseTo(11, 12);
    expect([...out.subarray(0, 3), ...out.subarray(7)]).toEqual([99, 99, 99, 99, 99]);
  });
});
