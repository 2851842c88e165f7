/**
 * Where the speed |P′(u)| of one cubic segment has a local minimum inside (0, 1): the places where it may
 * touch zero (a cusp, a reversal) and so have a kink. Quadrature rules converge slowly across a kink, and a
 * Gauss rule cannot see one nearer an interval's end than its outermost node, so the arc-length code
 * splits its integrals there.
 *
 * With P′ = A u² + B u + C, |P′|² is a quartic with at most two local minima; they are the roots where
 * g(u) = P′·P″ = 2|A|² u³ + 3 A·B u² + (|B|² + 2 A·C) u + B·C turns from negative to positive.
 * @param coefficients power-basis coefficients, 8 per segment ([ax, bx, cx, dx, ay, by, cy, dy]).
 * @param offset index of the segment's first coefficient (8 · segment).
 * @param out receives the minima, ascending, at out[at] and out[at + 1]; unused slots are set to NaN.
 * @returns how many minima were found (0, 1 or 2).
 */
export function speedMinima(coefficients: Float64Array, offset: number, out: Float64Array, at: number): number {
  const c = coefficients;
  const ax = 3 * c[offset]!;
  const bx = 2 * c[offset + 1]!;
  const cx = c[offset + 2]!;
  const ay = 3 * c[offset + 4]!;
  const by = 2 * c[offset + 5]!;
  const cy = c[offset + 6]!;
  const g3 = 2 * (ax * ax + ay * ay);
  const g2 = 3 * (ax * bx + ay * by);
  const g1 = bx * bx + by * by + 2 * (ax * cx + ay * cy);
  const g0 = bx * cx + by * cy;
  out[at] = NaN;
  out[at + 1] = NaN;
  // Split [0, 1] where g′ = 3 g3 u² + 2 g2 u + g1 vanishes, so g is monotone on each piece.
  let r1 = NaN;
  let r2 = NaN;
  if (g3 !== 0) {
    const disc = g2 * g2 - 3 * g3 * g1;
    if (disc > 0) {
      const q = -(g2 + Math.sign(g2 || 1) * Math.sqrt(disc));
      const ra = q / (3 * g3);
      const rb = g1 / q;
      r1 = Math.min(ra, rb);
      r2 = Math.max(ra, rb);
    }
  }
  let count = 0;
  let from = 0;
  for (let piece = 0; piece < 3; piece++) {
    const end = piece === 0 ? r1 : piece === 1 ? r2 : 1;
    if (!(end > from && end <= 1)) continue;
    const root = risingRoot(g3, g2, g1, g0, from, end);
    if (!Number.isNaN(root)) out[at + count++] = root;
    from = end;
  }
  return count;
}

/** The root of the cubic g in (lo, hi) if g rises through zero there (g monotone on the piece), else NaN. */
function risingRoot(g3: number, g2: number, g1: number, g0: number, lo: number, hi: number): number {
  let a = lo;
  let b = hi;
  if (!(((g3 * a + g2) * a + g1) * a + g0 < 0 && ((g3 * b + g2) * b + g1) * b + g0 > 0)) return NaN;
  let u = 0.5 * (a + b);
  for (let step = 0; step < 100 && b - a > 1e-15; step++) {
    const v = ((g3 * u + g2) * u + g1) * u + g0;
    if (v === 0) return u;
    if (v < 0) a = u;
    else b = u;
    const slope = (3 * g3 * u + 2 * g2) * u + g1;
    let next = u - v / slope;
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    if (next === u) break;
    u = next;
  }
  return u;
}
