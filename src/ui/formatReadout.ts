// Text of the panel's readouts. Each starts with its number (tests and users read it first), using the
// ASCII minus so that `parseFloat(text)` recovers the value.

const NONE = '—';

function fixed(value: number, digits: number): string {
  const s = value.toFixed(digits);
  // No "-0.0": a value that rounds to zero shows as zero.
  return Number(s) === 0 ? (0).toFixed(digits) : s;
}

/** A length in px with one decimal: "1234.5 px". Non-finite values show "—". */
export function formatLength(px: number): string {
  return Number.isFinite(px) ? `${fixed(px, 1)} px` : NONE;
}

/**
 * The path length in px with three decimals, "1234.568 px": fine enough that a grain or an arc-length method
 * change shows in the readout. Non-finite values show "—".
 */
export function formatPathLength(px: number): string {
  return Number.isFinite(px) ? `${fixed(px, 3)} px` : NONE;
}

/** A count, whole: "1024". */
export function formatCount(n: number): string {
  return Number.isFinite(n) ? String(Math.round(n)) : NONE;
}

/** A duration in ms with two decimals: "0.12 ms". */
export function formatMs(ms: number): string {
  return Number.isFinite(ms) ? `${fixed(ms, 2)} ms` : NONE;
}

/** A speed in px/s with one decimal: "200.0 px/s". */
export function formatSpeed(pxPerS: number): string {
  return Number.isFinite(pxPerS) ? `${fixed(pxPerS, 1)} px/s` : NONE;
}

/** Degrees wrapped into (−180, 180]. */
export function wrapDegrees(deg: number): number {
  const w = deg - 360 * Math.floor((deg + 180) / 360);
  return w === -180 ? 180 : w;
}

/**
 * A heading in whole degrees wrapped into (−180, 180] (0 = right, clockwise positive on screen),
 * followed by "mirrored" while the sprite is drawn mirrored: "-45° mirrored".
 */
export function formatHeading(deg: number, mirrored: boolean): string {
  if (!Number.isFinite(deg)) return mirrored ? `${NONE} mirrored` : NONE;
  let whole = Math.round(wrapDegrees(deg));
  if (whole === -180) whole = 180;
  if (whole === 0) whole = 0; // no "-0°"
  return mirrored ? `${whole}° mirrored` : `${whole}°`;
}
