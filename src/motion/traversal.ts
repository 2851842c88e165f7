// One traversal of the path, frame by frame: the frames a video shows and the rows a keyframe file lists.
// Frame k is the animation's state at t = k / fps exactly: a fresh AnimationState stepped by stepAnimation
// at now = 1000 · k / fps ms, so the export moves exactly as the app does (profile, loop mode, heading
// smoothing and mirror included).
import { createAnimationState, type AnimationState } from './animationState';
import { distanceFraction } from './distanceFraction';
import { rate } from './motionSeries';
import { stepAnimation, type DrivenPath, type MotionSettings, type StepInput } from './stepAnimation';

// The frame rates are in ./types, with the other lists the panel offers (the panel needs no traversal).
export { FRAME_RATES, type FrameRate } from './types';

/**
 * Time of one traversal, s: start to end for 'once' and 'loop', there and back for 'ping-pong'.
 * 0 when the path has no length.
 */
export function traversalDuration(settings: MotionSettings, length: number): number {
  if (!(length > 0)) return 0;
  const leg = length / settings.speed;
  return settings.loop === 'ping-pong' ? 2 * leg : leg;
}

/**
 * Frames in one traversal of `duration` s at `fps`: the frames at t = k / fps < duration for 'loop' and
 * 'ping-pong' (the next frame would be the first again), plus one frame at or after the end for 'once', so
 * the last frame shows the sprite arrived. At least 1.
 */
export function traversalFrameCount(settings: MotionSettings, duration: number, fps: number): number {
  if (!(fps > 0)) throw new RangeError(`The frame rate must be a number > 0 frames per second, got ${fps}.`);
  // A product that is an integer up to rounding (3 s × 30 fps) is that integer, not one more.
  const frames = Math.max(0, Math.ceil(duration * fps - 1e-9));
  return settings.loop === 'once' ? frames + 1 : Math.max(1, frames);
}

/** One traversal to step through in order. */
export interface Traversal {
  /** Frames per second. */
  readonly fps: number;
  /** Time of the traversal, s (see traversalDuration). */
  readonly duration: number;
  /** Frames: the states at t = k / fps, k ∈ [0, count). */
  readonly count: number;
  /**
   * Steps to frame k (k must be the previous call's k + 1, starting at 0) and returns the state; the same
   * record every call, overwritten by the next.
   */
  frame(k: number): Readonly<AnimationState>;
}

/**
 * One traversal of `path` under `settings` at `fps` frames per second.
 * @throws RangeError when the path has no length (nothing to traverse) or fps ≤ 0.
 */
export function createTraversal(settings: MotionSettings, path: DrivenPath, fps: number): Traversal {
  if (!(path.spline.segmentCount > 0 && path.arc.length > 0)) {
    throw new RangeError('There is no path to export: draw at least two points first.');
  }
  const duration = traversalDuration(settings, path.arc.length);
  const count = traversalFrameCount(settings, duration, fps);
  const state = createAnimationState();
  const input: { -readonly [K in keyof StepInput]: StepInput[K] } = { now: 0, settings, path, reducedMotion: false };
  // The first step decides autoplay and starts the clock, which then measures its first step from the
  // next one: prime with that step at t = 0, so frame k is stepped at k / fps with the clock already
  // running (the app's first frame likewise only starts the clock).
  stepAnimation(state, input);
  let next = 0;
  return {
    fps,
    duration,
    count,
    frame(k) {
      if (k !== next) throw new RangeError(`Frames are stepped in order: expected frame ${next}, got ${k}.`);
      next++;
      input.now = (1000 * k) / fps;
      return stepAnimation(state, input);
    },
  };
}

/** A traversal sampled at its frames, one entry per frame in each array. */
export interface TraversalSamples {
  readonly fps: number;
  /** Time of the traversal, s. */
  readonly duration: number;
  /** The target speed, px/s. */
  readonly target: number;
  /** Time of each frame, s: k / fps. */
  readonly t: Float64Array;
  /** Arc distance from the start of the path, px ∈ [0, length]. */
  readonly s: Float64Array;
  /** Sprite centre, world px. */
  readonly x: Float64Array;
  readonly y: Float64Array;
  /** Heading as the panel shows it, degrees ∈ (−180, 180]: 0 = right, clockwise positive on screen. */
  readonly angle: Float64Array;
  /** 1 where the sprite is flipped left-to-right (heading left), else 0. */
  readonly mirrored: Uint8Array;
  /** True speed along the path, px/s ≥ 0 (0 once a 'once' run has stopped). */
  readonly speed: Float64Array;
}

/**
 * The sprite's time, distance, position, heading, mirror and speed at every frame of one traversal. The
 * speed is the exact rate ds/dt: the tangent's length per unit fraction times the profile's rate over the
 * leg's time (as the plots compute it), so under uniform arc-length motion it is the target speed.
 */
export function sampleTraversal(settings: MotionSettings, path: DrivenPath, fps: number): TraversalSamples {
  const traversal = createTraversal(settings, path, fps);
  const n = traversal.count;
  const t = new Float64Array(n);
  const s = new Float64Array(n);
  const x = new Float64Array(n);
  const y = new Float64Array(n);
  const angle = new Float64Array(n);
  const mirrored = new Uint8Array(n);
  const speed = new Float64Array(n);
  const leg = path.arc.length / settings.speed;
  const fraction = (u: number): number => distanceFraction(settings.profile, u);
  for (let k = 0; k < n; k++) {
    const a = traversal.frame(k);
    t[k] = k / fps;
    s[k] = a.position.distance;
    x[k] = a.pose.x;
    y[k] = a.pose.y;
    angle[k] = a.headingDeg;
    mirrored[k] = a.heading.mirrored ? 1 : 0;
    // A 'once' run that has arrived stands still; at the instant of arrival it still has its speed.
    const stopped = a.clock.finished && t[k]! > traversal.duration + 1e-9;
    const tangent = Math.hypot(a.position.tx, a.position.ty);
    speed[k] = stopped ? 0 : (tangent * rate(fraction, a.clock.timeFraction)) / leg;
  }
  return { fps, duration: traversal.duration, target: settings.speed, t, s, x, y, angle, mirrored, speed };
}
