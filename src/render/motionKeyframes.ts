import type { LoopMode, TraversalSamples } from '../motion';
import { simplifyKeyframes } from './simplifyKeyframes';

/** Largest gap, px, between the distance keyframes (interpolated linearly) and Pathlab's distance. */
export const DISTANCE_TOLERANCE = 0.25;
/** Largest gap, degrees, between the heading keyframes and Pathlab's heading. */
export const HEADING_TOLERANCE = 0.25;

/** One traversal as the few keyframes an animation format interpolates: times in s from 0 to `duration`. */
export interface MotionKeyframes {
  /** Time of the traversal, s. */
  readonly duration: number;
  /** Distance along the path, px, at time t, linear between keys. */
  readonly distance: readonly (readonly [t: number, s: number])[];
  /** Heading, degrees (0 = right, clockwise), continuous (no jump across ±180°), linear between keys. */
  readonly heading: readonly (readonly [t: number, degrees: number])[];
  /** Where the mirror changes: held from each key to the next; the first at t = 0, the last at the end. */
  readonly mirror: readonly (readonly [t: number, mirrored: boolean])[];
}

/** Headings made continuous (no jump across ±180°), so that interpolating them turns the short way. */
function unwrapDegrees(angles: ArrayLike<number>, out: Float64Array): Float64Array {
  let prev = 0;
  for (let i = 0; i < angles.length; i++) {
    let a = angles[i]!;
    if (i > 0) a = prev + ((((a - prev + 180) % 360) + 360) % 360) - 180;
    out[i] = a;
    prev = a;
  }
  return out;
}

/**
 * The keyframes of one traversal from its dense samples (sampleTraversal at a high rate): the fewest samples
 * whose linear interpolation stays within DISTANCE_TOLERANCE of every sample's distance and within
 * HEADING_TOLERANCE of its heading, plus the changes of the mirror. The closing keyframe is at the end of the
 * traversal: the path's end (`length`) for 'once' and 'loop', its start again for 'ping-pong'.
 * @throws RangeError when the traversal takes no time.
 */
export function motionKeyframes(samples: TraversalSamples, length: number, loop: LoopMode): MotionKeyframes {
  const T = samples.duration;
  if (!(T > 0)) throw new RangeError('There is no motion to export: the path has no length.');
  // The rows before the end, and the closing row at T.
  let n = 0;
  while (n < samples.t.length && samples.t[n]! < T - 1e-9) n++;
  const t = new Float64Array(n + 1);
  const s = new Float64Array(n + 1);
  const heading = new Float64Array(n + 1);
  t.set(samples.t.subarray(0, n));
  s.set(samples.s.subarray(0, n));
  unwrapDegrees(samples.angle.subarray(0, Math.min(n + 1, samples.angle.length)), heading);
  t[n] = T;
  s[n] = loop === 'ping-pong' ? 0 : length;
  if (samples.angle.length <= n) heading[n] = heading[n - 1]!;

  const mirror: [number, boolean][] = [];
  let last: boolean | null = null;
  for (let i = 0; i < n; i++) {
    const m = samples.mirrored[i] === 1;
    if (m !== last) mirror.push([t[i]!, m]);
    last = m;
  }
  mirror.push([T, last ?? false]);
  return {
    duration: T,
    distance: simplifyKeyframes(t, s, DISTANCE_TOLERANCE).map((i) => [t[i]!, s[i]!] as const),
    heading: simplifyKeyframes(t, heading, HEADING_TOLERANCE).map((i) => [t[i]!, heading[i]!] as const),
    mirror,
  };
}
