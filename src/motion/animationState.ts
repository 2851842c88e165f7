import { copyClock, createClock, type ClockState } from './clock';
import type { HeadingState } from './heading';
import { createPathPosition, type PathPosition, type SplineParameter } from './pathPosition';
import { copyTelemetry, createTelemetryState, type TelemetryState } from './telemetry';
import type { LoopMode, Profile } from './types';

/**
 * Where and how a sprite is drawn: the one pose record of every sprite kind. Centre x, y in world px;
 * `angle`, the rotation in radians, clockwise positive on screen (y points down): the heading itself, or the
 * heading − π when mirrored; `mirrored`: flipped left-to-right after the rotation, so that a sprite heading
 * left is never upside down; `odometer`: total distance travelled, px, never decreasing (ping-pong adds both
 * ways), so wheels and legs always turn forwards.
 */
export interface SpritePose {
  x: number;
  y: number;
  angle: number;
  mirrored: boolean;
  odometer: number;
}

/**
 * Everything the animation of one sprite is, as plain data: the clock, where the sprite is on the path and
 * how it is turned, its odometer and measured speed, and what the motion was last synced to. A frame makes
 * the next state with stepAnimation; the renderer, the readouts, the plots (and anything else: a second
 * sprite, a recorder, an exporter) only read it. A second sprite is a second state.
 */
export interface AnimationState {
  readonly clock: ClockState;
  /** Whether the first frame has decided on autoplay. */
  started: boolean;
  /** Whether the sprite is drawn: from the first Play or Restart until the path is cleared. */
  shown: boolean;
  /** Whether the page is hidden: the clock then stands still. */
  hidden: boolean;
  /** Time of the previous frame, ms (the rAF clock); NaN when the next frame must not measure a step. */
  lastNow: number;
  /** Time the last step advanced the motion by, ms (0 on a first frame). */
  dt: number;
  /** Whether the last step had a path to drive on (at least one segment, length > 0). */
  drivable: boolean;
  /** Whether the sprite shows this frame: a drivable path and `shown`. */
  visible: boolean;
  /** What the motion was last synced to: the path's version, the target speed px/s, profile, loop, mode. */
  pathVersion: number;
  targetSpeed: number;
  profile: Profile | null;
  loop: LoopMode | null;
  arcLength: boolean | null;
  /** Grows whenever anything above changed, so the motion plots know to redraw their curves. */
  motionVersion: number;
  /** The sprite's position, tangent and arc distance (px from the start) on the path. */
  readonly position: PathPosition;
  /** The segment and u under the sprite. */
  readonly where: SplineParameter;
  /** The sprite's heading, rotation and mirror; `headingValid` false until the first drawn frame. */
  readonly heading: HeadingState;
  headingValid: boolean;
  /** The pose to draw. */
  readonly pose: SpritePose;
  /** Heading as the readout shows it, degrees (0 = right, clockwise positive on screen). */
  headingDeg: number;
  /** The motion fraction and direction of the last drawn frame (a step against the direction is a jump). */
  lastFraction: number;
  lastDirection: 1 | -1;
  /** Measured speed, px/s (0 while paused), from `telemetry`. */
  measuredSpeed: number;
  readonly telemetry: TelemetryState;
  /** Where the motion plots' marker goes: seconds into one forward traversal. */
  plotTime: number;
}

/** The state before the first frame: paused at the start, nothing shown. */
export function createAnimationState(): AnimationState {
  return {
    clock: createClock(),
    started: false,
    shown: false,
    hidden: false,
    lastNow: Number.NaN,
    dt: 0,
    drivable: false,
    visible: false,
    pathVersion: -1,
    targetSpeed: Number.NaN,
    profile: null,
    loop: null,
    arcLength: null,
    motionVersion: 0,
    position: createPathPosition(),
    where: { segment: 0, u: 0 },
    heading: { heading: 0, angle: 0, mirrored: false, target: 0 },
    headingValid: false,
    pose: { x: 0, y: 0, angle: 0, mirrored: false, odometer: 0 },
    headingDeg: 0,
    lastFraction: 0,
    lastDirection: 1,
    measuredSpeed: 0,
    telemetry: createTelemetryState({ windowMs: 250 }),
    plotTime: 0,
  };
}

/** Copies every field of `from` into `to`, nested records included (same telemetry capacity). */
export function copyAnimationState(from: Readonly<AnimationState>, to: AnimationState): void {
  copyClock(from.clock, to.clock);
  to.started = from.started;
  to.shown = from.shown;
  to.hidden = from.hidden;
  to.lastNow = from.lastNow;
  to.dt = from.dt;
  to.drivable = from.drivable;
  to.visible = from.visible;
  to.pathVersion = from.pathVersion;
  to.targetSpeed = from.targetSpeed;
  to.profile = from.profile;
  to.loop = from.loop;
  to.arcLength = from.arcLength;
  to.motionVersion = from.motionVersion;
  Object.assign(to.position, from.position);
  Object.assign(to.where, from.where);
  Object.assign(to.heading, from.heading);
  to.headingValid = from.headingValid;
  Object.assign(to.pose, from.pose);
  to.headingDeg = from.headingDeg;
  to.lastFraction = from.lastFraction;
  to.lastDirection = from.lastDirection;
  to.measuredSpeed = from.measuredSpeed;
  copyTelemetry(from.telemetry, to.telemetry);
  to.plotTime = from.plotTime;
}
