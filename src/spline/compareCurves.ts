import { createSpline } from './createSpline';
import { sampleSpline } from './sampleSpline';
import { SPLINE_KINDS, type Point, type SplineKind, type SplineOptions } from './types';

/**
 * The Cardinal tensions of the tension sweep: the lab's figures (τ = 0.2, 0.5, 1.2) and τ = 0, the
 * straight-segment limit.
 */
export const TENSION_SWEEP = [0, 0.2, 0.5, 1.2] as const;

/** Every curve kind but `current`, in SPLINE_KINDS order: the ghost curves drawn beside the current one. */
export function ghostKinds(current: SplineKind): SplineKind[] {
  return SPLINE_KINDS.filter((k) => k !== current);
}

/**
 * The polyline the same points make under other options (another kind, another tension): `grain` samples
 * per segment, as sampleSpline lays them out; into `out` when it fits. Points the options cannot make a
 * curve of give an empty polyline rather than an error, as a comparison must not stop the drawing.
 */
export function sampleCurve(
  points: readonly Point[],
  options: SplineOptions,
  grain: number,
  out?: Float64Array,
): Float64Array {
  try {
    return sampleSpline(createSpline(points, options), grain, out);
  } catch (error) {
    if (error instanceof RangeError) return new Float64Array(0);
    throw error;
  }
}
