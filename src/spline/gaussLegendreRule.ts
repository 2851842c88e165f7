/**
 * Gauss–Legendre rules on [−1, 1] with 1 … MAX_NODES nodes, computed once at load into flat typed arrays
 * so the integrator reads them without allocation.
 */

/** Most nodes of one Gauss–Legendre rule used; more would bisect less but cost more per interval. */
export const MAX_NODES = 24;

/**
 * Nodes (x) and weights (w) on [−1, 1] of the rules n = 1 … MAX_NODES, rule after rule: rule n occupies
 * OFFSET[n] … OFFSET[n + 1] − 1. Filled once below; read-only by contract.
 */
export const OFFSET = new Int32Array(MAX_NODES + 2);
export const NODES = new Float64Array(((MAX_NODES + 1) * MAX_NODES) / 2);
export const WEIGHTS = new Float64Array(NODES.length);

/** Legendre Pₙ(x) and its derivative by the three-term recurrence. */
function legendre(n: number, x: number): { p: number; dp: number } {
  let p0 = 1;
  let p1 = x;
  for (let k = 2; k <= n; k++) {
    const p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  return { p: p1, dp: (n * (x * p1 - p0)) / (x * x - 1) };
}

for (let n = 1, at = 0; n <= MAX_NODES; n++) {
  OFFSET[n] = at;
  for (let i = 1; i <= n; i++, at++) {
    if (n === 1) {
      NODES[at] = 0;
      WEIGHTS[at] = 2;
      continue;
    }
    // Newton from Tricomi's estimate of the i-th root; it converges to full precision in a few steps.
    let x = Math.cos((Math.PI * (i - 0.25)) / (n + 0.5));
    for (let step = 0; step < 100; step++) {
      const { p, dp } = legendre(n, x);
      const dx = p / dp;
      x -= dx;
      if (Math.abs(dx) <= 1e-16) break;
    }
    const { dp } = legendre(n, x);
    NODES[at] = x;
    WEIGHTS[at] = 2 / ((1 - x * x) * dp * dp);
  }
}
OFFSET[MAX_NODES + 1] = NODES.length;

/** The n-point Gauss–Legendre rule on [−1, 1] (1 ≤ n ≤ MAX_NODES), as used here: for tests and tools. */
export function gaussLegendreRule(n: number): { nodes: Float64Array; weights: Float64Array } {
  if (!(Number.isInteger(n) && n >= 1 && n <= MAX_NODES)) {
    throw new RangeError(`Gauss–Legendre rules here have 1 to ${MAX_NODES} nodes, not ${n}.`);
  }
  return { nodes: NODES.slice(OFFSET[n], OFFSET[n + 1]), weights: WEIGHTS.slice(OFFSET[n], OFFSET[n + 1]) };
}
