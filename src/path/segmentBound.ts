/**
 * Whether segment `i` of a curve with power-basis `c` (8 numbers per segment: x's p, q, r, w, then y's) may
 * meet left … right × top … bottom (world px): false when a box that holds its exact one
 * (|x(u) − w| ≤ |p| + |q| + |r| on [0, 1]) misses the rectangle. A few operations, for loops over every segment
 * that look closer only at those near a small rectangle.
 */
export function segmentMayMeet(
  c: Float64Array,
  i: number,
  left: number,
  right: number,
  top: number,
  bottom: number,
): boolean {
  const o = 8 * i;
  const rx = Math.abs(c[o]!) + Math.abs(c[o + 1]!) + Math.abs(c[o + 2]!);
  const ry = Math.abs(c[o + 4]!) + Math.abs(c[o + 5]!) + Math.abs(c[o + 6]!);
  const wx = c[o + 3]!,
    wy = c[o + 7]!;
  return wx + rx >= left && wx - rx <= right && wy + ry >= top && wy - ry <= bottom;
}
