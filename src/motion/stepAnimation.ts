import { newArcPoint, type ArcLength, type Spline } from '../spline';
import { copyAnimationState, type AnimationState } from './animationState';
import {
  clockAdvance,
  clockDistance,
  clockPause,
  clockPlay,
  clockRestart,
  clockSeek,
  clockSetDuration,
  clockSetLoop,
  clockSetProfile,
  durationFor,
} from './clock';
import { updateHeading } from './heading';
import { pathPosition } from './pathPosition';
import { plotTimeFraction } from './plotTimeFraction';
import { telemetryReady, telemetryRecord, telemetryReset, telemetrySpeed } from './telemetry';
import type { LoopMode, Profile } from './types';

/** The settings the motion reads (a document's Settings has them all). */
export interface MotionSettings {
  /** Target speed, px/s > 0: the average over one traversal. */
  readonly speed: number;
  readonly profile: Profile;
  readonly loop: LoopMode;
  /** Arc-length parameterisation (true) or motion uniform in the spline parameter (false). */
  readonly arcLength: boolean;
}

/** The path the sprite drives on; `version` grows whenever the spline or its table changes. */
export interface DrivenPath {
  readonly spline: Spline;
  readonly arc: ArcLength;
  readonly version: number;
}

/** What one frame steps with, besides the previous state. */
export interface StepInput {
  /** Time of this frame, ms, on any monotonic clock (the rAF timestamp). */
  readonly now: number;
  readonly settings: MotionSettings;
  readonly path: DrivenPath;
  /** The user prefers reduced motion: a path there on the first frame does not start playing. */
  readonly reducedMotion: boolean;
}

/** Whether two profiles are the same curve (kind and parameters), without allocating. */
function sameProfile(a: Profile, b: Profile): boolean {
  if (a === b) return true;
  if (a.kind !== b.kind) return false;
  if (a.kind === 'sine-pieces' && b.kind === 'sine-pieces') return a.k1 === b.k1 && a.k2 === b.k2;
  if (a.kind === 'parabolic' && b.kind === 'parabolic') return a.t1 === b.t1 && a.t2 === b.t2;
  return true;
}

/**
 * The motion fraction (from the start of the path, as clockSeek takes it) that puts the sprite at arc
 * distance `distance` px under the given parameterisation.
 */
function fractionAtDistance(arc: ArcLength, segments: number, arcLength: boolean, distance: number): number {
  if (arcLength) return distance / arc.length;
  const p = arc.at(distance, scratch);
  return (p.segment + p.u) / segments;
}
const scratch = newArcPoint();

/** The heading's options, shared by every frame (the defaults). */
const HEADING_OPTIONS = {};

/** Play (true) or pause (false). Playing shows the sprite; pausing zeroes the measured speed. */
export function setPlaying(state: AnimationState, playing: boolean): void {
  if (playing === state.clock.playing) return;
  if (playing) {
    state.shown = true;
    clockPlay(state.clock);
  } else {
    clockPause(state.clock);
  }
  stopMeasuring(state);
  if (!playing) state.measuredSpeed = 0;
}

/** Back to the start of the path, keeping play or pause; shows the sprite. */
export function restartAnimation(state: AnimationState): void {
  const playing = state.clock.playing;
  clockRestart(state.clock);
  if (!playing) clockPause(state.clock);
  state.shown = true;
  state.headingValid = false;
  stopMeasuring(state);
}

/** The page was hidden or shown again: the next frame measures its step from itself, not from before. */
export function setHidden(state: AnimationState, hidden: boolean): void {
  state.hidden = hidden;
  stopMeasuring(state);
}

/** Whether the loop must keep running: playing, the page visible and a path to drive on. */
export function isAnimating(state: Readonly<AnimationState>): boolean {
  return state.clock.playing && !state.hidden && state.drivable;
}

function stopMeasuring(state: AnimationState): void {
  state.lastNow = Number.NaN;
  telemetryReset(state.telemetry);
}

/** Brings the clock up to date with the settings and the path; returns whether anything changed. */
function sync(a: AnimationState, settings: MotionSettings, path: DrivenPath): boolean {
  const profileChanged = a.profile === null || !sameProfile(settings.profile, a.profile);
  if (
    path.version === a.pathVersion &&
    settings.speed === a.targetSpeed &&
    !profileChanged &&
    settings.loop === a.loop &&
    settings.arcLength === a.arcLength
  ) {
    return false;
  }
  a.pathVersion = path.version;
  a.targetSpeed = settings.speed;
  // Duration = length / speed: the target speed is the average over one traversal. The clock keeps the
  // fraction travelled when the duration, the profile or the loop mode changes: no jump.
  clockSetDuration(a.clock, durationFor(path.arc.length, settings.speed));
  if (profileChanged) clockSetProfile(a.clock, settings.profile);
  a.profile = settings.profile;
  if (settings.loop !== a.loop) clockSetLoop(a.clock, settings.loop);
  a.loop = settings.loop;
  // Switching the parameterisation keeps the sprite at the same distance along the path.
  const { spline, arc } = path;
  if (a.arcLength !== null && settings.arcLength !== a.arcLength && spline.segmentCount > 0 && arc.length > 0) {
    clockSeek(a.clock, fractionAtDistance(arc, spline.segmentCount, settings.arcLength, a.position.distance));
  }
  a.arcLength = settings.arcLength;
  a.motionVersion++;
  return true;
}

/**
 * One frame of the animation: the next state from the previous one, the time now, the settings and the
 * path. Syncs the clock to the settings, advances it by the elapsed time (clamped by the clock), decides
 * autoplay on the first frame (a path already there plays unless reduced motion is preferred), stops and
 * rewinds when the path goes away, then places the sprite: position and tangent at the clock's fraction,
 * heading and mirror along the direction of travel, odometer, measured speed and the plots' time. Reads
 * only its arguments and writes only `out`, which may be `prev` (then nothing is copied or allocated).
 */
export function stepAnimation(prev: AnimationState, input: StepInput, out: AnimationState = prev): AnimationState {
  if (out !== prev) copyAnimationState(prev, out);
  const a = out;
  const { now, settings, path } = input;
  const clock = a.clock;
  const changed = sync(a, settings, path);
  const dt = Number.isNaN(a.lastNow) ? 0 : now - a.lastNow;
  a.lastNow = now;
  a.dt = dt;
  if (clock.playing && !a.hidden) {
    clockAdvance(clock, dt);
    if (clock.finished) setPlayingStopped(a); // 'once' reached the end
  }

  const { spline, arc } = path;
  const drivable = spline.segmentCount > 0 && arc.length > 0;
  if (!a.started) {
    a.started = true;
    if (drivable && !input.reducedMotion) setPlaying(a, true);
  }
  if (!drivable && a.drivable) {
    // The path is gone (Clear, or edited down to nothing): stop and rewind, so the next Play starts the
    // sprite from the start of the new path. (Play pressed on an empty path stays armed: the sprite starts
    // when the path is drawn.)
    setPlaying(a, false);
    clockRestart(clock);
    clockPause(clock);
    a.shown = false;
    a.headingValid = false;
  }
  a.drivable = drivable;
  a.visible = drivable && a.shown;
  if (!a.visible) return a;

  const fraction = clockDistance(clock);
  const dir = clock.direction;
  const lastDistance = a.position.distance;
  const pos = pathPosition(arc, spline, settings.arcLength, fraction, a.position, a.where);
  // A wrap to the start (loop mode), a restart or an edit moves the sprite without driving it there: the
  // fraction steps against the direction of travel.
  const wrapped = dir === a.lastDirection && (dir > 0 ? fraction < a.lastFraction : fraction > a.lastFraction);
  const jumped = changed || wrapped;
  const lastDirection = a.lastDirection;
  a.lastFraction = fraction;
  a.lastDirection = dir;
  const pose = a.pose;
  if (!jumped) pose.odometer += drivenDistance(lastDistance, pos.distance, lastDirection, dir, arc.length);

  // Heading along the direction of travel: reversed on ping-pong's way back.
  const heading = updateHeading(
    a.headingValid ? a.heading : null,
    dir * pos.tx,
    dir * pos.ty,
    dt,
    HEADING_OPTIONS,
    a.heading,
  );
  a.headingValid = true;
  pose.x = pos.x;
  pose.y = pos.y;
  pose.angle = heading.angle;
  pose.mirrored = heading.mirrored;
  a.headingDeg = (heading.heading * 180) / Math.PI;

  if (jumped) telemetryReset(a.telemetry);
  if (clock.playing && !a.hidden) {
    telemetryRecord(a.telemetry, now, pos.x, pos.y);
    if (telemetryReady(a.telemetry)) a.measuredSpeed = telemetrySpeed(a.telemetry);
  }
  a.plotTime = (plotTimeFraction(clock.profile, clock.timeFraction, dir) * clock.duration) / 1000;
  return a;
}

/**
 * The distance driven from `from` to `to` (px along the path of length `length`) in one frame. A frame in
 * which ping-pong turns round drives to the end it turned at and back: to the far end and back when it was
 * going forward, to the start and back when it was coming back. One turn per frame is counted: a frame longer
 * than a whole traversal (a path shorter than the distance driven in the clock's 100 ms clamp) counts only the
 * legs it can tell apart.
 */
function drivenDistance(from: number, to: number, wasGoing: 1 | -1, going: 1 | -1, length: number): number {
  if (wasGoing === going) return Math.abs(to - from);
  return wasGoing > 0 ? length - from + (length - to) : from + to;
}

/** The clock stopped by itself (a 'once' run ended): as a pause. */
function setPlayingStopped(a: AnimationState): void {
  stopMeasuring(a);
  a.measuredSpeed = 0;
}
