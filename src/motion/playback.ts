import { distanceFraction, inverseDistanceFraction, validateProfile } from './distanceFraction';
import { LOOP_MODES, type LoopMode, type Profile } from './types';

export interface PlaybackOptions {
  /** Time of one traversal, ms, ≥ 0 (Infinity stands still); default 1000. See durationFor. */
  duration?: number;
  /** Default uniform. */
  profile?: Profile;
  /** Default 'loop'. */
  loop?: LoopMode;
  /** Longest step one tick or advance may make, ms (> 0): a longer gap (a hidden tab) is clamped; default 100. */
  maxStepMs?: number;
}

/**
 * A playback clock: pure state, no timers and no DOM. The app calls tick(now) from its animation frame
 * (or advance(dt)); the clock turns real elapsed time into the fraction of the path travelled through the
 * profile. Changing the duration, the profile or the loop mode keeps the distance fraction where it is.
 */
export interface Playback {
  readonly playing: boolean;
  /** True once a 'once' traversal has reached its end (play() then starts again from the start). */
  readonly finished: boolean;
  /** Fraction of the current traversal's time elapsed, u ∈ [0, 1]. */
  readonly timeFraction: number;
  /** Where the car is: fraction of the path's length from its start, ∈ [0, 1]. */
  readonly distanceFraction: number;
  /** 1 while travelling from the start to the end, −1 on a ping-pong's way back. */
  readonly direction: 1 | -1;
  /** Time of one traversal, ms. */
  readonly duration: number;
  readonly profile: Profile;
  readonly loop: LoopMode;
  play(): void;
  pause(): void;
  /** play() when paused, pause() when playing. */
  toggle(): void;
  /** Back to the start, forwards, and playing. */
  restart(): void;
  /**
   * Advances by the time since the previous tick, `nowMs` from any monotonic clock (the rAF timestamp,
   * performance.now()). The first tick after play() only sets the reference; a step is clamped to maxStepMs.
   */
  tick(nowMs: number): void;
  /** Advances by dtMs of real time (clamped to [0, maxStepMs]) when playing. */
  advance(dtMs: number): void;
  /** New traversal time, ms ≥ 0 (speed or path length changed): the distance fraction does not move. */
  setDuration(ms: number): void;
  /** New profile: the time fraction is recomputed (the profile inverted) so the distance fraction does not move. */
  setProfile(profile: Profile): void;
  /** New loop mode; leaving ping-pong on the way back turns forwards at the same place. */
  setLoop(loop: LoopMode): void;
  /** Puts the car at distance fraction d ∈ [0, 1] (clamped) in the current direction. */
  seek(d: number): void;
}

/**
 * Traversal time, ms, for a path of `length` px at an average `speed` px/s: duration = length / speed.
 * @throws RangeError unless length ≥ 0 and speed > 0 are finite.
 */
export function durationFor(length: number, speed: number): number {
  if (!(Number.isFinite(length) && length >= 0)) {
    throw new RangeError(`Path length must be a finite number ≥ 0 px, got ${length}.`);
  }
  if (!(Number.isFinite(speed) && speed > 0))
    throw new RangeError(`Speed must be a finite number > 0 px/s, got ${speed}.`);
  return (1000 * length) / speed;
}

/** Creates a paused playback clock at the start of the path. */
export function createPlayback(options: PlaybackOptions = {}): Playback {
  const { duration = 1000, profile = { kind: 'uniform' }, loop = 'loop', maxStepMs = 100 } = options;
  if (!(maxStepMs > 0)) throw new RangeError(`maxStepMs must be a number > 0 ms, got ${maxStepMs}.`);
  return new PlaybackClock(checkDuration(duration), checkProfile(profile), checkLoop(loop), maxStepMs);
}

function checkDuration(ms: number): number {
  if (!(typeof ms === 'number' && ms >= 0)) {
    throw new RangeError(`Duration must be a number ≥ 0 ms (Infinity to stand still), got ${String(ms)}.`);
  }
  return ms;
}

function checkProfile(profile: Profile): Profile {
  validateProfile(profile);
  return profile;
}

function checkLoop(loop: LoopMode): LoopMode {
  if (!(LOOP_MODES as readonly string[]).includes(loop)) {
    throw new RangeError(`Loop mode must be 'once', 'loop' or 'ping-pong', got ${JSON.stringify(loop)}.`);
  }
  return loop;
}

class PlaybackClock implements Playback {
  playing = false;
  finished = false;
  timeFraction = 0;
  direction: 1 | -1 = 1;
  /** The previous tick's timestamp, NaN until the first tick after play(). */
  private last = NaN;

  constructor(
    public duration: number,
    public profile: Profile,
    public loop: LoopMode,
    private readonly maxStepMs: number,
  ) {}

  get distanceFraction(): number {
    const d = distanceFraction(this.profile, this.timeFraction);
    return this.direction > 0 ? d : 1 - d;
  }

  play(): void {
    if (this.finished) this.rewind();
    this.playing = true;
    this.last = NaN;
  }

  pause(): void {
    this.playing = false;
    this.last = NaN;
  }

  toggle(): void {
    if (this.playing) this.pause();
    else this.play();
  }

  restart(): void {
    this.rewind();
    this.play();
  }

  private rewind(): void {
    this.timeFraction = 0;
    this.direction = 1;
    this.finished = false;
  }

  tick(nowMs: number): void {
    if (!this.playing || !Number.isFinite(nowMs)) return;
    const last = this.last;
    this.last = nowMs;
    if (!Number.isNaN(last)) this.advance(nowMs - last);
  }

  advance(dtMs: number): void {
    if (!this.playing || !(dtMs > 0)) return;
    const dt = dtMs < this.maxStepMs ? dtMs : this.maxStepMs;
    if (this.duration === 0) {
      // A path without length: a 'once' run is over at once; a loop has nowhere to go.
      if (this.loop === 'once') this.finish();
      return;
    }
    let u = this.timeFraction + dt / this.duration;
    if (u < 1) {
      this.timeFraction = u;
      return;
    }
    if (this.loop === 'once') {
      this.finish();
      return;
    }
    const laps = Math.floor(u);
    u -= laps;
    if (this.loop === 'ping-pong' && laps % 2 === 1) this.direction = this.direction > 0 ? -1 : 1;
    this.timeFraction = u;
  }

  private finish(): void {
    this.timeFraction = 1;
    this.finished = true;
    this.playing = false;
    this.last = NaN;
  }

  setDuration(ms: number): void {
    // The distance fraction depends on the time fraction only, which stays.
    this.duration = checkDuration(ms);
  }

  setProfile(profile: Profile): void {
    const d = this.distanceFraction;
    this.profile = checkProfile(profile);
    this.timeFraction = inverseDistanceFraction(profile, this.direction > 0 ? d : 1 - d);
  }

  setLoop(loop: LoopMode): void {
    const d = this.distanceFraction;
    this.loop = checkLoop(loop);
    if (loop !== 'ping-pong' && this.direction < 0) {
      this.direction = 1;
      this.timeFraction = inverseDistanceFraction(this.profile, d);
    }
    if (loop !== 'once' && this.finished) this.finished = false;
  }

  seek(d: number): void {
    if (Number.isNaN(d)) throw new RangeError('The distance fraction must be a number in [0, 1], got NaN.');
    const p = d > 0 ? (d < 1 ? d : 1) : 0;
    this.timeFraction = inverseDistanceFraction(this.profile, this.direction > 0 ? p : 1 - p);
    this.finished = false;
  }
}
