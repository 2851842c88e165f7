import type { Profile } from './types';

const HALF_PI = Math.PI / 2;

/**
 * Throws a RangeError saying what is wrong when a profile's parameters are out of range:
 * sine-pieces needs 0 ≤ k1 ≤ k2 ≤ 1, parabolic 0 ≤ t1 ≤ t2 ≤ 1 (finite numbers).
 */
export function validateProfile(profile: Profile): void {
  switch (profile.kind) {
    case 'uniform':
    case 'accelerate':
    case 'decelerate':
    case 'ease-in-out':
      return;
    case 'sine-pieces': {
      checkPair('sine-pieces', 'k1', profile.k1, 'k2', profile.k2);
      return;
    }
    case 'parabolic': {
      checkPair('parabolic', 't1', profile.t1, 't2', profile.t2);
      return;
    }
    default:
      throw new RangeError(`Unknown motion profile ${JSON.stringify((profile as { kind?: unknown }).kind)}.`);
  }
}

function checkPair(kind: string, a: string, va: number, b: string, vb: number): void {
  checkUnit(kind, a, va);
  checkUnit(kind, b, vb);
  if (va > vb) throw new RangeError(`The ${kind} profile needs ${a} ≤ ${b}, got ${a} = ${va} > ${b} = ${vb}.`);
}

function checkUnit(kind: string, name: string, v: number): void {
  if (!(typeof v === 'number' && v >= 0 && v <= 1)) {
    throw new RangeError(`The ${kind} profile needs ${name} in [0, 1], got ${String(v)}.`);
  }
}

/**
 * The fraction of the distance travelled after the fraction u ∈ [0, 1] (clamped) of the traversal time:
 * monotone, 0 at 0 and 1 at 1, its derivative the speed relative to the average.
 * - uniform: u. accelerate: speed ∝ sin(πu/2), 1 − cos(πu/2). decelerate: speed ∝ cos(πu/2), sin(πu/2).
 *   ease-in-out: (1 − cos πu)/2.
 * - sine-pieces (Parent, Computer Animation, §3.2 "sinusoidal pieces"): a quarter sine ease-in over
 *   [0, k1], constant speed over [k1, k2], a quarter sine ease-out over [k2, 1]; speed continuous.
 * - parabolic (Parent, §3.2 "constant acceleration"): constant acceleration over [0, t1], constant speed
 *   v₀ = 2 / (1 + t2 − t1) over [t1, t2], constant deceleration to 0 over [t2, 1]; speed continuous.
 * @throws RangeError for bad profile parameters (see validateProfile) or a NaN u.
 */
export function distanceFraction(profile: Profile, u: number): number {
  if (Number.isNaN(u)) throw new RangeError('The time fraction u must be a number in [0, 1], got NaN.');
  const t = u > 0 ? (u < 1 ? u : 1) : 0;
  switch (profile.kind) {
    case 'uniform':
      return t;
    case 'accelerate':
      return 1 - Math.cos(HALF_PI * t);
    case 'decelerate':
      return Math.sin(HALF_PI * t);
    case 'ease-in-out':
      return (1 - Math.cos(Math.PI * t)) / 2;
    case 'sine-pieces':
      validateProfile(profile);
      return sinePieces(profile.k1, profile.k2, t);
    case 'parabolic':
      validateProfile(profile);
      return parabolic(profile.t1, profile.t2, t);
    default:
      validateProfile(profile);
      return t;
  }
}

/** Parent's ease(t, k1, k2): distance of the unnormalised curve over its total f = 2k1/π + k2 − k1 + 2(1 − k2)/π. */
function sinePieces(k1: number, k2: number, t: number): number {
  const r1 = (2 * k1) / Math.PI;
  const r2 = (2 * (1 - k2)) / Math.PI;
  const total = r1 + (k2 - k1) + r2;
  let s: number;
  if (t < k1) s = r1 * (1 - Math.cos(HALF_PI * (t / k1)));
  else if (t <= k2) s = r1 + (t - k1);
  else s = r1 + (k2 - k1) + r2 * Math.sin(HALF_PI * ((t - k2) / (1 - k2)));
  return Math.min(1, s / total);
}

/** Parent's constant-acceleration ease: v₀ = 2 / (1 + t2 − t1) so the distance is 1 at t = 1. */
function parabolic(t1: number, t2: number, t: number): number {
  const v0 = 2 / (1 + t2 - t1);
  let s: number;
  if (t < t1) s = (v0 * t * t) / (2 * t1);
  else if (t <= t2) s = v0 * (t1 / 2 + (t - t1));
  else {
    const d = t - t2;
    s = v0 * (t1 / 2 + (t2 - t1) + d - (d * d) / (2 * (1 - t2)));
  }
  return Math.min(1, s);
}

/**
 * The time fraction u ∈ [0, 1] at which the profile has covered the distance fraction d ∈ [0, 1]
 * (clamped): the inverse of distanceFraction, by bisection (to 1e-15; not for per-frame use, but cheap).
 * Where the profile is flat (never, for the profiles here, except at an end) the earliest such u.
 */
export function inverseDistanceFraction(profile: Profile, d: number): number {
  validateProfile(profile);
  if (Number.isNaN(d)) throw new RangeError('The distance fraction must be a number in [0, 1], got NaN.');
  if (d <= 0) return 0;
  if (d >= 1) return 1;
  if (profile.kind === 'uniform') return d;
  let lo = 0;
  let hi = 1;
  for (let k = 0; k < 60 && hi - lo > 1e-15; k++) {
    const mid = 0.5 * (lo + hi);
    if (distanceFraction(profile, mid) < d) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}
