/**
 * The length, px, of one segment's cubic Bézier control polygon |B₁ − B₀| + |B₂ − B₁| + |B₃ − B₂|, computed
 * from its power-basis coefficients (B₀ = d, B₁ = d + c/3, B₂ = d + (2c + b)/3, B₃ = a + b + c + d; the
 * offset d cancels). It bounds the segment's arc length from above: de Casteljau subdivision never lengthens
 * the polygon (triangle inequality) and its polygons converge to the curve. So a tolerance relative to it is
 * the relative tolerance of the segment, or looser by at most the polygon/arc ratio.
 * @param offset index of the segment's first coefficient (8 · segment).
 */
export function controlPolygonLength(coefficients: Float64Array, offset: number): number {
  const c = coefficients;
  const o = offset;
  const bx1 = c[o + 2]! / 3;
  const by1 = c[o + 6]! / 3;
  const bx2 = c[o + 1]! / 3 + 2 * bx1;
  const by2 = c[o + 5]! / 3 + 2 * by1;
  const bx3 = c[o]! + c[o + 1]! + c[o + 2]!;
  const by3 = c[o + 4]! + c[o + 5]! + c[o + 6]!;
  return (
    Math.sqrt(bx1 * bx1 + by1 * by1) +
    Math.sqrt((bx2 - bx1) ** 2 + (by2 - by1) ** 2) +
    Math.sqrt((bx3 - bx2) ** 2 + (by3 - by2) ** 2)
  );
}
