/**
 * Where a layer drawn later will be opaque, in blocks of OCCLUDER_CELL × OCCLUDER_CELL device px: what is
 * drawn under such a block before that layer is composited over it cannot show, so the rasters under it
 * (the curve, the markers) may leave it out. `cells[r · stride + c]` is 1 where every pixel of the block at
 * column c, row r is opaque. Made for a canvas of width × height device px; of no use on another.
 */
export interface Occluder {
  readonly cells: Uint8Array;
  /**
   * 1 where a block and its eight neighbours are opaque (set by snappedDots' `settle`): anything within
   * OCCLUDER_CELL px (along each axis) of a point in such a block is hidden, so one look-up clears a small disc.
   */
  readonly inner: Uint8Array;
  /** 1 where a block and its eight neighbours are inner: a small disc centred within OCCLUDER_CELL px of a point in it is hidden. */
  readonly inner2: Uint8Array;
  readonly stride: number;
  readonly width: number;
  readonly height: number;
}

/** log2 of the side of an occluder's blocks, device px. */
export const OCCLUDER_SHIFT = 3;
export const OCCLUDER_CELL = 1 << OCCLUDER_SHIFT;

/** An occluder for a canvas of width × height device px, nothing opaque yet. */
export function createOccluder(width: number, height: number): Occluder {
  const stride = Math.ceil(width / OCCLUDER_CELL);
  const count = stride * Math.ceil(height / OCCLUDER_CELL);
  return {
    cells: new Uint8Array(count),
    inner: new Uint8Array(count),
    inner2: new Uint8Array(count),
    stride,
    width,
    height,
  };
}

/**
 * Whether every block that the device-px box x0..x1 × y0..y1 (exclusive ends, clipped to the canvas) touches
 * is opaque in `occluder`; false for a box wholly off the canvas.
 */
export function occluded(occluder: Occluder, x0: number, y0: number, x1: number, y1: number): boolean {
  const ax = Math.max(0, Math.floor(x0)),
    bx = Math.min(occluder.width, Math.ceil(x1));
  const ay = Math.max(0, Math.floor(y0)),
    by = Math.min(occluder.height, Math.ceil(y1));
  if (ax >= bx || ay >= by) return false;
  const { cells, stride } = occluder;
  const c1 = (bx - 1) >> OCCLUDER_SHIFT;
  for (let r = ay >> OCCLUDER_SHIFT, r1 = (by - 1) >> OCCLUDER_SHIFT; r <= r1; r++) {
    for (let c = ax >> OCCLUDER_SHIFT; c <= c1; c++) if (cells[r * stride + c] === 0) return false;
  }
  return true;
}
