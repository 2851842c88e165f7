import type { Spline } from '../spline/types';
import type { ArcLength } from '../spline';
import { createPathPosition, pathPosition } from './pathPosition';

/** One traversal of the path sampled at n ≥ 2 uniform times t_k = duration · k / (n − 1). */
export interface MotionSeries {
  /** Time of one traversal, s (> 0). */
  readonly duration: number;
  /** Distance along the path at each sample time, px. */
  readonly distance: Float64Array;
  /** True speed at each sample time, px/s. */
  readonly speed: Float64Array;
  /** The target (average) speed, px/s. */
  readonly target: number;
  /** Path length, px. */
  readonly length: number;
}

export interface MotionSeriesInput {
  arc: ArcLength;
  spline: Spline;
  /** Arc-length parameterisation on (fraction of distance) or off (fraction of the spline parameter). */
  arcLength: boolean;
  /** Target speed, px/s (> 0): the average over one traversal, so duration = length / speed. */
  speed: number;
  /** The motion profile: fraction travelled ∈ [0, 1] at fraction of time u ∈ [0, 1], monotone. */
  fraction: (u: number) => number;
  /** Sample count, ≥ 2; default 241. */
  samples?: number;
}

/** Step of the central difference for the profile's rate: its error is O(h²) ≈ 1e-10 on smooth laws. */
const H = 1e-5;

/** d fraction / du by second-order differences: central inside, three-point one-sided at the ends. */
export function rate(fraction: (u: number) => number, u: number): number {
  if (u < H) return (-3 * fraction(u) + 4 * fraction(u + H) - fraction(u + 2 * H)) / (2 * H);
  if (u > 1 - H) return (3 * fraction(u) - 4 * fraction(u - H) + fraction(u - 2 * H)) / (2 * H);
  return (fraction(u + H) - fraction(u - H)) / (2 * H);
}

/**
 * Distance and true speed against time over one traversal, for the plots. With arc-length
 * parameterisation the speed is length/duration times the profile's rate; without, it is the spline's
 * actual speed |dP/du| · segments times that rate, so it varies with the segment lengths even when the
 * profile is uniform. Null when the path has no length.
 */
export function motionSeries(input: MotionSeriesInput): MotionSeries | null {
  const { arc, spline, arcLength, speed, fraction } = input;
  const n = Math.max(2, Math.floor(input.samples ?? 241));
  const length = arc.length;
  if (spline.segmentCount === 0 || !(length > 0) || !(speed > 0)) return null;
  const duration = length / speed;
  const distance = new Float64Array(n);
  const v = new Float64Array(n);
  const pos = createPathPosition();
  for (let k = 0; k < n; k++) {
    const u = k / (n - 1);
    const f = Math.min(Math.max(fraction(u), 0), 1);
    pathPosition(arc, spline, arcLength, f, pos);
    distance[k] = pos.distance;
    // ds/dt = |d position / d fraction| · d fraction / du · du/dt.
    v[k] = (Math.hypot(pos.tx, pos.ty) * rate(fraction, u)) / duration;
  }
  return { duration, distance, speed: v, target: speed, length };
}
