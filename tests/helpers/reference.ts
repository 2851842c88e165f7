import type { Point, Spline } from '../../src/spline/types';

/**
 * Independent high-precision references for the arc-length tests: composite Gauss–Legendre with nodes
 * computed here by Newton's method on the Legendre polynomial (not the integrator under test), and an
 * s → point inverse by plain bisection.
 */

/** Nodes and weights of the n-point Gauss–Legendre rule on [−1, 1]. */
export function legendreRule(n: number): { nodes: number[]; weights: number[] } {
  const nodes: number[] = [];
  const weights: number[] = [];
  for (let i = 1; i <= n; i++) {
    let x = Math.cos((Math.PI * (i - 0.25)) / (n + 0.5));
    let dp = 0;
    for (let iter = 0; iter < 100; iter++) {
      // Three-term recurrence for Pₙ(x) and its derivative.
      let p0 = 1;
      let p1 = x;
      for (let k = 2; k <= n; k++) {
        const p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = (n * (x * p1 - p0)) / (x * x - 1);
      const dx = p1 / dp;
      x -= dx;
      if (Math.abs(dx) < 1e-16) break;
    }
    nodes.push(x);
    weights.push(2 / ((1 - x * x) * dp * dp));
  }
  return { nodes, weights };
}

const RULE = legendreRule(20);

/** ∫ₐᵇ f by composite 20-point Gauss–Legendre on `panels` equal panels. */
export function compositeGauss(f: (x: number) => number, a: number, b: number, panels: number): number {
  let sum = 0;
  const h = (b - a) / panels;
  for (let p = 0; p < panels; p++) {
    const c = a + (p + 0.5) * h;
    let s = 0;
    for (let k = 0; k < RULE.nodes.length; k++) s += RULE.weights[k]! * f(c + 0.5 * h * RULE.nodes[k]!);
    sum += 0.5 * h * s;
  }
  return sum;
}

/** |dP/du| of a segment through the spline's own derivative method. */
export function speedOf(spline: Spline, segment: number): (u: number) => number {
  return (u) => {
    const d = spline.derivative(segment, u);
    return Math.hypot(d.x, d.y);
  };
}

/** Reference length of one segment from u = 0 to u (default 1). */
export function referenceSegmentLength(spline: Spline, segment: number, u = 1, panels = 64): number {
  return compositeGauss(speedOf(spline, segment), 0, u, panels);
}

/** Reference total length and cumulative lengths at segment joints. */
export function referenceLengths(spline: Spline, panels = 64): { length: number; joints: number[] } {
  const joints = [0];
  let sum = 0;
  for (let i = 0; i < spline.segmentCount; i++) {
    sum += referenceSegmentLength(spline, i, 1, panels);
    joints.push(sum);
  }
  return { length: sum, joints };
}

/** The reference point at arc distance s: segment from the joints, then u by 60 bisections. */
export function referencePointAt(
  spline: Spline,
  joints: readonly number[],
  s: number,
  panels = 32,
): Point & { segment: number; u: number } {
  let segment = 0;
  while (segment < spline.segmentCount - 1 && joints[segment + 1]! <= s) segment++;
  const target = s - joints[segment]!;
  let lo = 0;
  let hi = 1;
  for (let k = 0; k < 60; k++) {
    const mid = 0.5 * (lo + hi);
    if (referenceSegmentLength(spline, segment, mid, panels) < target) lo = mid;
    else hi = mid;
  }
  const u = 0.5 * (lo + hi);
  return { ...spline.point(segment, u), segment, u };
}
