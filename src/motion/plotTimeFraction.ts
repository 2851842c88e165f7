import { distanceFraction, inverseDistanceFraction } from './distanceFraction';
import type { Profile } from './types';

/**
 * Where the plots' marker goes, as a time fraction ∈ [0, 1] of one forward traversal: the forward time at
 * which the car is where it is now. Going forward that is the clock's own time fraction; on ping-pong's way
 * back the car is at motion fraction 1 − d(t), so the marker is mirrored to the forward time that reaches
 * it (for a symmetric profile simply 1 − t), and the s(t) marker shows the car's real distance.
 */
export function plotTimeFraction(profile: Profile, timeFraction: number, direction: 1 | -1): number {
  if (direction > 0) return timeFraction;
  return inverseDistanceFraction(profile, 1 - distanceFraction(profile, timeFraction));
}
