import { speed } from './complexSegment';
import { legendreRule } from './reference';

const RULE = legendreRule(20);

/**
 * High-precision ∫ₐᵇ |P′| of one segment (coefficients [ax, bx, cx, dx, ay, by, cy, dy]), independent of the
 * code under test: 20-point Gauss on panels graded geometrically (ratio 2, down to 2⁻⁶⁰) towards the point of
 * [a, b] nearest each of `zeros` (the real parts of P′'s zeros), so that a near-cusp at distance d is met by
 * panels no wider than about d. Negative when b < a.
 */
export function gradedSpeedIntegral(c: Float64Array, a: number, b: number, zeros: readonly number[]): number {
  if (a > b) return -gradedSpeedIntegral(c, b, a, zeros);
  const cuts = new Set<number>([a, b]);
  for (const re of zeros) {
    const r = Math.min(b, Math.max(a, re));
    cuts.add(r);
    for (let k = 1; k <= 60; k++) {
      if (r - 2 ** -k > a) cuts.add(r - 2 ** -k);
      if (r + 2 ** -k < b) cuts.add(r + 2 ** -k);
    }
  }
  const sorted = [...cuts].sort((p, q) => p - q);
  let sum = 0;
  for (let j = 0; j + 1 < sorted.length; j++) {
    const mid = (sorted[j]! + sorted[j + 1]!) / 2;
    const half = (sorted[j + 1]! - sorted[j]!) / 2;
    let s = 0;
    for (let k = 0; k < RULE.nodes.length; k++) s += RULE.weights[k]! * speed(c, mid + half * RULE.nodes[k]!);
    sum += half * s;
  }
  return sum;
}
