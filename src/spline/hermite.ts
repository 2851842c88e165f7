/**
 * Writes the power-basis coefficients [a, b, c, d] of one coordinate of the cubic Hermite segment from p1 to
 * p2 with end derivatives m1, m2 (per unit u) at out[o … o+3]:
 * a = 2p1 − 2p2 + m1 + m2, b = −3p1 + 3p2 − 2m1 − m2, c = m1, d = p1.
 */
export function writeHermite(out: Float64Array, o: number, p1: number, p2: number, m1: number, m2: number): void {
  out[o] = 2 * (p1 - p2) + m1 + m2;
  out[o + 1] = 3 * (p2 - p1) - 2 * m1 - m2;
  out[o + 2] = m1;
  out[o + 3] = p1;
}
