import { isClosed } from './isClosed';
import { resolveOptions } from './resolveOptions';
import type { SplineOptions } from './types';

/**
 * How many segments createSpline makes from `pointCount` control points (without building the curve).
 * Windowed kinds: open with phantoms n − 1, open with ends 'none' n − 3, closed (n ≥ 3) n, never below 0.
 * Bézier: open ceil((n − 1)/3), closed (n ≥ 3) ceil(n/3). Natural (ends do not apply): open n − 1, closed n.
 * @param pointCount a non-negative integer.
 * @throws RangeError if pointCount is not a non-negative integer; the errors of resolveOptions.
 */
export function segmentCountFor(pointCount: number, options: SplineOptions): number {
  if (!Number.isInteger(pointCount) || pointCount < 0) {
    throw new RangeError(`Point count must be a non-negative integer; got ${String(pointCount)}.`);
  }
  const resolved = resolveOptions(options);
  const closed = isClosed(pointCount, resolved);
  if (resolved.kind === 'bezier') {
    if (closed) return Math.ceil(pointCount / 3);
    return pointCount < 2 ? 0 : Math.ceil((pointCount - 1) / 3);
  }
  if (closed) return pointCount;
  if (resolved.kind === 'natural') return Math.max(0, pointCount - 1);
  if (resolved.ends === 'none') return Math.max(0, pointCount - 3);
  // Two phantoms: |E| = n + 2, and a one-point curve has no segment.
  return Math.max(0, pointCount - 1);
}
