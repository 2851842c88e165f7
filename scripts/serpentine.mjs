// The benchmarks' path: rows of points drawn back and forth with a small zigzag, as a long drawn path fills
// the canvas. The defaults are the 1,000-point path at scale 1 (40 a row, 22 px apart); LARGE_SPACING is the spacing
// of the 10,000- and 100,000-point documents (200 a row, 6 px apart).

/** The spacing of the larger documents. */
export const LARGE_SPACING = { perRow: 200, x0: 10, y0: 10, dx: 6, dy: 8, zigzag: 3 };

/** `n` points of the serpentine, world px. */
export function serpentine(n, { perRow = 40, x0 = 30, y0 = 25, dx = 22, dy = 30, zigzag = 8 } = {}) {
  const points = [];
  for (let i = 0; i < n; i++) {
    const row = Math.floor(i / perRow);
    const k = i % perRow;
    const col = row % 2 === 0 ? k : perRow - 1 - k;
    points.push({ x: x0 + col * dx, y: y0 + row * dy + (k % 2) * zigzag });
  }
  return points;
}
