import type { HeadingConvention } from './types';

/** How the sprite is turned and mirrored this frame. */
export interface HeadingState {
  /** Direction of travel as drawn (smoothed), rad ∈ (−π, π], atan2 convention of the tangent's coordinates. */
  heading: number;
  /**
   * Rotation to give the sprite, rad ∈ (−π, π]: the heading itself, or heading − π when mirrored, so a
   * sprite drawn facing +x is never upside down. Draw with rotate(angle) then, if mirrored, scale(−1, 1).
   */
  angle: number;
  /** Whether the sprite is flipped horizontally (it is heading left). */
  mirrored: boolean;
  /** Direction of the last non-zero tangent, rad ∈ (−π, π]: where the smoothing is turning to. */
  target: number;
}

export interface HeadingOptions {
  /** How far past vertical the heading must go before the mirror flips, rad ∈ [0, π/2); default 10°. */
  hysteresis?: number;
  /** Turn smoothing (exponential, the shortest way round); default true. */
  smoothing?: boolean;
  /** Time constant of the smoothing, ms > 0: the remaining turn shrinks by e each turnTimeMs; default 50. */
  turnTimeMs?: number;
}

const DEFAULT_HYSTERESIS = (10 * Math.PI) / 180;
const DEFAULT_TURN_MS = 50;
const TWO_PI = 2 * Math.PI;

/** An angle mapped into (−π, π]. */
export function wrapAngle(a: number): number {
  const w = a - TWO_PI * Math.floor((a + Math.PI) / TWO_PI);
  return w === -Math.PI ? Math.PI : w;
}

/**
 * The sprite's heading, rotation and mirror after one frame, from the path's tangent (tx, ty) (any length:
 * only its direction counts) and the previous state. Pure; pass `out` (it may be `previous`) to allocate
 * nothing.
 * - A zero or non-finite tangent (a cusp, duplicate points, no path) holds the last direction.
 * - With smoothing the drawn heading approaches the tangent's direction exponentially in time,
 *   h += wrap(target − h)·(1 − e^(−dt/τ)), the shortest way round (never a spin across ±180°) and
 *   independent of the frame rate. Without, it is the tangent's direction.
 * - The mirror turns on when |heading| > π/2 + hysteresis and off when |heading| < π/2 − hysteresis, so
 *   driving straight up or down with a wobble does not flicker.
 * @param previous the last frame's state, or null on the first frame (then no smoothing or hysteresis).
 * @param dtMs time since the previous frame, ms (≤ 0 is no time).
 */
export function updateHeading(
  previous: HeadingState | null,
  tx: number,
  ty: number,
  dtMs: number,
  options: HeadingOptions = {},
  out: HeadingState = { heading: 0, angle: 0, mirrored: false, target: 0 },
): HeadingState {
  const { hysteresis = DEFAULT_HYSTERESIS, smoothing = true, turnTimeMs = DEFAULT_TURN_MS } = options;
  if (!(hysteresis >= 0 && hysteresis < Math.PI / 2)) {
    throw new RangeError(`Heading hysteresis must be an angle in [0, π/2) rad, got ${hysteresis}.`);
  }
  if (!(turnTimeMs > 0)) throw new RangeError(`Turn time must be a number > 0 ms, got ${turnTimeMs}.`);
  const moving = Number.isFinite(tx) && Number.isFinite(ty) && (tx !== 0 || ty !== 0);
  let target: number;
  let heading: number;
  let mirrored: boolean;
  if (previous === null) {
    target = moving ? Math.atan2(ty, tx) : 0;
    heading = target;
    mirrored = Math.abs(heading) > Math.PI / 2;
  } else {
    target = moving ? Math.atan2(ty, tx) : previous.target;
    if (smoothing) {
      const keep = dtMs > 0 ? Math.exp(-dtMs / turnTimeMs) : 1;
      heading = wrapAngle(previous.heading + wrapAngle(target - previous.heading) * (1 - keep));
    } else {
      heading = target;
    }
    const off = Math.abs(heading);
    mirrored = previous.mirrored ? off > Math.PI / 2 - hysteresis : off > Math.PI / 2 + hysteresis;
  }
  out.heading = heading;
  out.target = target;
  out.mirrored = mirrored;
  out.angle = mirrored ? wrapAngle(heading - Math.PI) : heading;
  return out;
}

/**
 * A heading in degrees in `convention`, from the animation's heading (screen convention: 0 = +x, clockwise
 * positive, y down). The math convention turns the other way: y up mirrors the angle.
 */
export function headingIn(convention: HeadingConvention | undefined, screenDeg: number): number {
  return convention === 'screen' ? screenDeg : -screenDeg;
}
