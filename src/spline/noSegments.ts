// The arc length of a path with no segments (fewer control points than its curve needs): a table measures
// nothing, and asking it for a point is an error.
import type { ArcLength } from './arcLength';
import type { ArcMethod } from './types';

/** What asking a path with no segments for a point says. */
export const NO_SEGMENTS = 'The path has no segments: it needs more control points.';

/**
 * The ArcLength of a path with no segments, as parameterize gives for one (length 0; `at`, `atParameter` and
 * `distanceAt` throw), without the code that measures one with segments.
 */
export function noSegmentsArc(method: ArcMethod): ArcLength {
  const none = (): never => {
    throw new RangeError(NO_SEGMENTS);
  };
  return Object.freeze({ length: 0, segmentCount: 0, method, at: none, atParameter: none, distanceAt: none });
}
