import { distanceFraction, inverseDistanceFraction, validateProfile } from './distanceFraction';
import { LOOP_MODES, type LoopMode, type Profile } from './types';

/**
 * The playback clock as plain data: how far through a traversal the motion is. The functions below turn
 * real elapsed time into the fraction of the path travelled through the profile; they write only the record
 * they are given, and changing the duration, the profile or the loop mode keeps the distance fraction where
 * it is.
 */
export interface ClockState {
  playing: boolean;
  /** True once a 'once' traversal has reached its end (playing then starts again from the start). */
  finished: boolean;
  /** Fraction of the current traversal's time elapsed, u ∈ [0, 1]. */
  timeFraction: number;
  /** 1 while travelling from the start to the end, −1 on a ping-pong's way back. */
  direction: 1 | -1;
  /** Time of one traversal, ms ≥ 0 (Infinity stands still). */
  duration: number;
  profile: Profile;
  loop: LoopMode;
  /** Longest step one advance may make, ms > 0: a longer gap (a hidden tab) is clamped. */
  maxStepMs: number;
}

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

function checkDuration(ms: number): number {
  if (!(typeof ms === 'number' && ms >= 0)) {
    throw new RangeError(`Duration must be a number ≥ 0 ms (Infinity to stand still), got ${String(ms)}.`);
  }
  return ms;
}

function checkLoop(loop: LoopMode): LoopMode {
  if (!(LOOP_MODES as readonly string[]).includes(loop)) {
    const modes = LOOP_MODES.map((m) => `'${m}'`);
    throw new RangeError(
      `Loop mode must be ${modes.slice(0, -1).join(', ')} or ${modes[modes.length - 1]!}, got ${JSON.stringify(loop)}.`,
    );
  }
  return loop;
}

/** A paused clock at the start of the path. @throws RangeError for a bad option, naming it. */
export function createClock(options: PlaybackOptions = {}): ClockState {
  const { duration = 1000, profile = { kind: 'uniform' }, loop = 'loop', maxStepMs = 100 } = options;
  if (!(maxStepMs > 0)) throw new RangeError(`maxStepMs must be a number > 0 ms, got ${maxStepMs}.`);
  validateProfile(profile);
  return {
    playing: false,
    finished: false,
    timeFraction: 0,
    direction: 1,
    duration: checkDuration(duration),
    profile,
    loop: checkLoop(loop),
    maxStepMs,
  };
}

/** Copies every field of `from` into `to`. */
export function copyClock(from: Readonly<ClockState>, to: ClockState): void {
  to.playing = from.playing;
  to.finished = from.finished;
  to.timeFraction = from.timeFraction;
  to.direction = from.direction;
  to.duration = from.duration;
  to.profile = from.profile;
  to.loop = from.loop;
  to.maxStepMs = from.maxStepMs;
}

/** Where the car is: fraction of the path's length from its start, ∈ [0, 1]. */
export function clockDistance(clock: Readonly<ClockState>): number {
  const d = distanceFraction(clock.profile, clock.timeFraction);
  return clock.direction > 0 ? d : 1 - d;
}

function rewind(clock: ClockState): void {
  clock.timeFraction = 0;
  clock.direction = 1;
  clock.finished = false;
}

/** Starts (or resumes) the clock; a finished 'once' run starts again from the start. */
export function clockPlay(clock: ClockState): void {
  if (clock.finished) rewind(clock);
  clock.playing = true;
}

export function clockPause(clock: ClockState): void {
  clock.playing = false;
}

/** Back to the start, forwards, and playing. */
export function clockRestart(clock: ClockState): void {
  rewind(clock);
  clockPlay(clock);
}

function finish(clock: ClockState): void {
  clock.timeFraction = 1;
  clock.finished = true;
  clock.playing = false;
}

/** Advances by dtMs of real time (clamped to [0, maxStepMs]) when playing. */
export function clockAdvance(clock: ClockState, dtMs: number): void {
  if (!clock.playing || !(dtMs > 0)) return;
  const dt = dtMs < clock.maxStepMs ? dtMs : clock.maxStepMs;
  if (clock.duration === 0) {
    // A path without length: a 'once' run is over at once; a loop has nowhere to go.
    if (clock.loop === 'once') finish(clock);
    return;
  }
  let u = clock.timeFraction + dt / clock.duration;
  if (u < 1) {
    clock.timeFraction = u;
    return;
  }
  if (clock.loop === 'once') {
    finish(clock);
    return;
  }
  const laps = Math.floor(u);
  u -= laps;
  if (clock.loop === 'ping-pong' && laps % 2 === 1) clock.direction = clock.direction > 0 ? -1 : 1;
  clock.timeFraction = u;
}

/** New traversal time, ms ≥ 0 (speed or path length changed): the distance fraction does not move. */
export function clockSetDuration(clock: ClockState, ms: number): void {
  // The distance fraction depends on the time fraction only, which stays.
  clock.duration = checkDuration(ms);
}

/** New profile: the time fraction is recomputed (the profile inverted) so the distance fraction does not move. */
export function clockSetProfile(clock: ClockState, profile: Profile): void {
  const d = clockDistance(clock);
  validateProfile(profile);
  clock.profile = profile;
  clock.timeFraction = inverseDistanceFraction(profile, clock.direction > 0 ? d : 1 - d);
}

/** New loop mode; leaving ping-pong on the way back turns forwards at the same place. */
export function clockSetLoop(clock: ClockState, loop: LoopMode): void {
  const d = clockDistance(clock);
  clock.loop = checkLoop(loop);
  if (loop !== 'ping-pong' && clock.direction < 0) {
    clock.direction = 1;
    clock.timeFraction = inverseDistanceFraction(clock.profile, d);
  }
  if (loop !== 'once' && clock.finished) clock.finished = false;
}

/** Puts the car at distance fraction d ∈ [0, 1] (clamped) in the current direction. */
export function clockSeek(clock: ClockState, d: number): void {
  if (Number.isNaN(d)) throw new RangeError('The distance fraction must be a number in [0, 1], got NaN.');
  const p = d > 0 ? (d < 1 ? d : 1) : 0;
  clock.timeFraction = inverseDistanceFraction(clock.profile, clock.direction > 0 ? p : 1 - p);
  clock.finished = false;
}

/**
 * A playback clock as an object, for callers that keep one clock and tick it with timestamps: the same
 * functions as above over a ClockState of its own.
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

/** Creates a paused playback clock at the start of the path. */
export function createPlayback(options: PlaybackOptions = {}): Playback {
  const c = createClock(options);
  /** The previous tick's timestamp, NaN until the first tick after play(). */
  let last = Number.NaN;
  // Only play() and restart() set playing again, and both clear `last`: a finished run needs no reset here.
  const advance = (dtMs: number): void => {
    clockAdvance(c, dtMs);
  };
  return {
    get playing() {
      return c.playing;
    },
    get finished() {
      return c.finished;
    },
    get timeFraction() {
      return c.timeFraction;
    },
    get distanceFraction() {
      return clockDistance(c);
    },
    get direction() {
      return c.direction;
    },
    get duration() {
      return c.duration;
    },
    get profile() {
      return c.profile;
    },
    get loop() {
      return c.loop;
    },
    play() {
      clockPlay(c);
      last = Number.NaN;
    },
    pause() {
      clockPause(c);
      last = Number.NaN;
    },
    toggle() {
      if (c.playing) this.pause();
      else this.play();
    },
    restart() {
      clockRestart(c);
      last = Number.NaN;
    },
    tick(nowMs) {
      if (!c.playing || !Number.isFinite(nowMs)) return;
      const prev = last;
      last = nowMs;
      if (!Number.isNaN(prev)) advance(nowMs - prev);
    },
    advance,
    setDuration: (ms) => {
      clockSetDuration(c, ms);
    },
    setProfile: (profile) => {
      clockSetProfile(c, profile);
    },
    setLoop: (loop) => {
      clockSetLoop(c, loop);
    },
    seek: (d) => {
      clockSeek(c, d);
    },
  };
}
