import { describe, expect, it } from 'vitest';
import { MAX_NODES, gaussLegendreRule } from '../../src/spline/gaussLegendreRule';
import { expectClose } from '../helpers/close';
import { legendreRule } from '../helpers/reference';

describe('gaussLegendreRule', () => {
  it('agrees with the test helper’s rule (the same Newton recurrence, written separately), weights positive, sum 2', () => {
    for (let n = 1; n <= MAX_NODES; n++) {
      const { nodes, weights } = gaussLegendreRule(n);
      const expected = legendreRule(n);
      const order = (xs: ArrayLike<number>): number[] => Array.from(xs).sort((p, q) => p - q);
      // legendreRule(1) starts Newton at cos(π·0.75/1.5) = 0, the exact node.
      const want = order(expected.nodes);
      order(nodes).forEach((x, i) => {
        expectClose(x, want[i]!, 1e-14, `n = ${n} node ${i}`);
      });
      expect(Array.from(weights).every((w) => w > 0)).toBe(true);
      expectClose(
        Array.from(weights).reduce((s, w) => s + w, 0),
        2,
        1e-14,
        `n = ${n} weight sum`,
      );
    }
  });

  it('rule n integrates every polynomial of degree ≤ 2n − 1 exactly, and not degree 2n', () => {
    for (let n = 1; n <= MAX_NODES; n++) {
      const { nodes, weights } = gaussLegendreRule(n);
      const integrate = (d: number): number => nodes.reduce((s, x, i) => s + weights[i]! * x ** d, 0);
      for (let d = 0; d <= 2 * n - 1; d++) {
        expectClose(integrate(d), d % 2 === 0 ? 2 / (d + 1) : 0, 1e-13, `n = ${n}, x^${d}`);
      }
      expect(Math.abs(integrate(2 * n) - 2 / (2 * n + 1))).toBeGreaterThan(1e-14);
    }
  });

  it('rejects a node count outside 1 … MAX_NODES', () => {
    for (const n of [0, MAX_NODES + 1, 2.5, NaN]) expect(() => gaussLegendreRule(n)).toThrow(RangeError);
  });
});
