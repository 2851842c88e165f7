import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { speedMinima } from '../../src/spline/speedMinima';
import { expectClose } from '../helpers/close';

/**
 * The local minima of |P′|² in (0, 1) found by brute force, independently of speedMinima's cubic: the places
 * where (|P′|²)′/2 = P′·P″, evaluated from P′ and P″ directly, turns from negative to positive on a grid of
 * 2048 steps, each refined by bisection. Null when a sign change lies within 1e-3 of an end or of another, or
 * P′·P″ is tiny at a grid point next to one (a touching root): cases the grid cannot settle.
 */
function bruteMinima(v: readonly number[]): number[] | null {
  const [ax, bx, cx, , ay, by, cy] = v as [number, number, number, number, number, number, number];
  const h = (u: number): number => {
    const dx = 3 * ax * u * u + 2 * bx * u + cx;
    const dy = 3 * ay * u * u + 2 * by * u + cy;
    return dx * (6 * ax * u + 2 * bx) + dy * (6 * ay * u + 2 * by);
  };
  const n = 2048;
  const scale = Math.max(1, ...v.map(Math.abs)) ** 2;
  const changes: number[] = [];
  const found: number[] = [];
  for (let i = 0; i < n; i++) {
    const lo = i / n;
    const hi = (i + 1) / n;
    const hl = h(lo);
    const hh = h(hi);
    if (Math.sign(hl) !== Math.sign(hh)) {
      if (Math.abs(hl) < 1e-6 * scale || Math.abs(hh) < 1e-6 * scale) return null;
      changes.push(lo);
      if (hl < 0) {
        let a = lo;
        let b = hi;
        for (let k = 0; k < 200; k++) {
          const m = 0.5 * (a + b);
          if (h(m) < 0) a = m;
          else b = m;
        }
        found.push(0.5 * (a + b));
      }
    }
  }
  for (let i = 0; i < changes.length; i++) {
    if (changes[i]! < 1e-3 || changes[i]! > 1 - 1e-3) return null;
    if (i > 0 && changes[i]! - changes[i - 1]! < 1e-3) return null;
  }
  return found;
}

/** One coefficient: often 0 (so that A, B or C vanish in one coordinate or both), else a whole number. */
const coefficient = fc.oneof(fc.constant(0), fc.integer({ min: -60, max: 60 }));

/**
 * A segment whose speed dips twice: P′ = (k(u − p)(u − q), e(u − r)) turned by θ, a line reversing twice (e
 * = 0) or a curve that nearly does, so that both roots of g′ fall inside (0, 1).
 */
const twoDips = fc
  .tuple(
    fc.double({ min: 0.05, max: 0.45, noNaN: true }),
    fc.double({ min: 0.55, max: 0.95, noNaN: true }),
    fc.double({ min: 0, max: 1, noNaN: true }),
    fc.double({ min: 50, max: 800, noNaN: true }),
    fc.double({ min: -3, max: 3, noNaN: true }),
    fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
  )
  .map(([p, q, r, k, e, theta]) => {
    const cos = Math.cos(theta);
    const sin = Math.sin(theta);
    // Power basis of the unturned segment: x = k(u³/3 − (p + q)u²/2 + pq·u), y = e(u²/2 − r·u), both from 0.
    const x = [k / 3, (-k * (p + q)) / 2, k * p * q];
    const y = [0, e / 2, -e * r];
    const tx = x.map((xi, i) => cos * xi - sin * y[i]!);
    const ty = x.map((xi, i) => sin * xi + cos * y[i]!);
    return [tx[0]!, tx[1]!, tx[2]!, 11, ty[0]!, ty[1]!, ty[2]!, -4];
  });

describe('speedMinima against a brute-force search', () => {
  it('finds the same minima on any cubic segment, at any offset, into any slot pair, touching no other slot', () => {
    fc.assert(
      fc.property(
        fc.oneof(fc.array(coefficient, { minLength: 8, maxLength: 8 }), twoDips),
        fc.integer({ min: 0, max: 2 }),
        fc.integer({ min: 0, max: 3 }),
        (v, segment, at) => {
          const expected = bruteMinima(v);
          fc.pre(expected !== null);
          // The segment among others filled with a different curve, so reading the wrong one shows.
          const all = new Float64Array(24).fill(7);
          for (let s = 0; s < 3; s++) if (s !== segment) all.set([5, -9, 2, 1, -3, 8, -4, 6], 8 * s);
          all.set(v, 8 * segment);
          const out = new Float64Array(6).fill(-1);
          const count = speedMinima(all, 8 * segment, out, at);
          const what = `[${v.join(', ')}]`;
          expect(count, what).toBe(expected.length);
          for (let k = 0; k < count; k++) expectClose(out[at + k]!, expected[k]!, 1e-9, `${what} minimum ${k}`);
          for (let k = count; k < 2; k++) expect(out[at + k], `${what} unused slot ${k}`).toBeNaN();
          for (let k = 0; k < 6; k++) if (k < at || k > at + 1) expect(out[k], `${what} slot ${k}`).toBe(-1);
        },
      ),
      { seed: 2027, numRuns: 400 },
    );
  });
});

describe('speedMinima at the edges of its case analysis', () => {
  function minimaOf(values: number[]): number[] {
    const out = new Float64Array(2);
    const count = speedMinima(Float64Array.from(values), 0, out, 0);
    return Array.from(out.slice(0, count));
  }

  it('finds the stationary point of a line that only pauses (x = (u − ½)³: g′ has a double root there)', () => {
    const found = minimaOf([1, -1.5, 0.75, 0, 0, 0, 0, 0]);
    expect(found).toHaveLength(1);
    expectClose(found[0]!, 0.5, 1e-4);
  });

  it('splits at both roots of g′ when P′·P″ has no u² term (x = u³ − ¾u, A·B = 0)', () => {
    const found = minimaOf([1, 0, -0.75, 0, 0, 0, 0, 0]);
    expect(found).toHaveLength(1);
    expectClose(found[0]!, 0.5, 1e-12);
  });

  it('reports no minimum outside (0, 1): x′ = 3(u + 0.8)(u − 0.3) has only 0.3, x′ = 3(u − 1.5)(u − 2) none', () => {
    const one = minimaOf([1, 0.75, -0.72, 0, 0, 0, 0, 0]);
    expect(one).toHaveLength(1);
    expectClose(one[0]!, 0.3, 1e-12);
    expect(minimaOf([1, -5.25, 9, 0, 0, 0, 0, 0])).toEqual([]);
  });

  it('reports none where the speed only falls, or falls to zero exactly at u = 1', () => {
    expect(minimaOf([0, -0.5, 2, 0, 0, 0, 0, 0])).toEqual([]); // x′ = 2 − u
    expect(minimaOf([0, 1, -2, 0, 0, 0, 0, 0])).toEqual([]); // x′ = 2u − 2
    // P′ = (1 − u)·(3u + 1, 2): d|P′|²/du = −4(1 − u)(9u² + 1) < 0 on [0, 1), yet P′·P″ has a local maximum
    // inside (0, 1), where it is still negative.
    expect(minimaOf([-1, 1, 1, 0, 0, -1, 2, 0])).toEqual([]);
  });

  it('splits at a root of g′ exactly at u = 0 (|B|² + 2A·C = 0, so q = −(g2 ± √disc) must not cancel to 0)', () => {
    // x′ = 3u² − 1.5u − 0.375 = 3(u − (1 − √3)/4)(u − (1 + √3)/4): the speed rises to a maximum at u = ¼
    // (x″ = 0) and falls to rest at (1 + √3)/4, where the line reverses. g′ has its roots at 0 and ½.
    const found = minimaOf([1, -0.75, -0.375, 0, 0, 0, 0, 0]);
    expect(found).toHaveLength(1);
    expectClose(found[0]!, (1 + Math.sqrt(3)) / 4, 1e-12);
  });

  it('converges where Newton starts off the root: x′ = 3(u² + 2u − 1) reverses at √2 − 1', () => {
    const found = minimaOf([1, 3, -3, 0, 0, 0, 0, 0]);
    expect(found).toHaveLength(1);
    expectClose(found[0]!, Math.SQRT2 - 1, 1e-12);
  });

  it('bisects where Newton meets a zero slope: P′ = (3(u − ½)² − 3/8, 1.5u) has its minimum at ½ − 2^(−4/3)', () => {
    // P′·P″ = 18(u − ½)³ + 9/8: g′ has a double root at ½ (no split), where the search starts, so the first
    // Newton step divides by 0 and leaves the bracket.
    const found = minimaOf([1, -1.5, 0.375, 0, 0, 0.75, 0, 0]);
    expect(found).toHaveLength(1);
    expectClose(found[0]!, 0.5 - 2 ** (-4 / 3), 1e-12);
  });

  it('finds a pause off the middle: x′ = (3u − 1)² (g = 6(3u − 1)³, a triple root: to 1e-4)', () => {
    const found = minimaOf([3, -3, 1, 0, 0, 0, 0, 0]);
    expect(found).toHaveLength(1);
    expectClose(found[0]!, 1 / 3, 1e-4);
  });
});
