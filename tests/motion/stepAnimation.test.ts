import { describe, expect, it } from 'vitest';
import {
  copyAnimationState,
  createAnimationState,
  isAnimating,
  restartAnimation,
  setHidden,
  setPlaying,
  stepAnimation,
  type AnimationState,
  type DrivenPath,
  type MotionSettings,
} from '../../src/motion';
import { createSpline, parameterize, type Point } from '../../src/spline';
import { expectClose, expectPointClose } from '../helpers/close';

const WAVE: Point[] = [
  { x: 0, y: 0 },
  { x: 100, y: 40 },
  { x: 220, y: -30 },
  { x: 300, y: 60 },
  { x: 420, y: 10 },
];

function pathOf(points: readonly Point[], version = 1): DrivenPath {
  const spline = createSpline(points, { kind: 'cardinal' });
  return { spline, arc: parameterize(spline), version };
}

const SETTINGS: MotionSettings = { speed: 200, profile: { kind: 'uniform' }, loop: 'loop', arcLength: true };

/** Steps `state` in place through frames `dt` ms apart, starting at `from` ms. Returns the last time. */
function run(
  state: AnimationState,
  path: DrivenPath,
  frames: number,
  dt = 16,
  settings: MotionSettings = SETTINGS,
  from = 1000,
): number {
  let now = from;
  for (let k = 0; k < frames; k++, now += dt) stepAnimation(state, { now, settings, path, reducedMotion: false });
  return now - dt;
}

describe('stepAnimation', () => {
  it('on an empty path: nothing shows, nothing plays, and Play stays armed', () => {
    const a = createAnimationState();
    const empty = pathOf([]);
    run(a, empty, 3);
    expect([a.visible, a.drivable, a.clock.playing, a.started]).toEqual([false, false, false, true]);
    setPlaying(a, true);
    run(a, empty, 3);
    expect(a.clock.playing).toBe(true);
    expect(a.visible).toBe(false);
    expect(isAnimating(a)).toBe(false);
  });

  it('a path there on the first frame starts playing, unless the user prefers reduced motion', () => {
    const path = pathOf(WAVE);
    const a = createAnimationState();
    stepAnimation(a, { now: 0, settings: SETTINGS, path, reducedMotion: false });
    expect([a.clock.playing, a.visible, isAnimating(a)]).toEqual([true, true, true]);
    const b = createAnimationState();
    stepAnimation(b, { now: 0, settings: SETTINGS, path, reducedMotion: true });
    expect([b.clock.playing, b.visible, isAnimating(b)]).toEqual([false, false, false]);
  });

  it('drives at the target speed with arc length on: distance = speed × elapsed time, odometer too', () => {
    const path = pathOf(WAVE);
    const a = createAnimationState();
    // The first frame decides autoplay and the second sets the time reference: 51 frames, 49 steps.
    run(a, path, 51);
    expectClose(a.position.distance, (200 * 49 * 16) / 1000, 1e-9);
    expectClose(a.pose.odometer, a.position.distance, 1e-9);
    // The measured speed is the target speed (the path is smooth; the meter reads chords over 250 ms).
    expectClose(a.measuredSpeed, 200, 2e-3);
    expect(a.dt).toBe(16);
  });

  it('places the sprite at P(u) of the segment and u it reports, in both parameterisations', () => {
    const path = pathOf(WAVE);
    for (const arcLength of [true, false]) {
      const a = createAnimationState();
      run(a, path, 40, 16, { ...SETTINGS, arcLength });
      const p = path.spline.point(a.where.segment, a.where.u);
      expectPointClose(a.pose, p, 1e-9);
      expectClose(a.position.distance, path.arc.distanceAt(a.where.segment, a.where.u), 1e-9);
    }
  });

  it('writes only `out`: the previous state is left as it was, and out equals an in-place step', () => {
    const path = pathOf(WAVE);
    const prev = createAnimationState();
    run(prev, path, 10);
    const snapshot = createAnimationState();
    copyAnimationState(prev, snapshot);
    const out = createAnimationState();
    stepAnimation(prev, { now: 2000, settings: SETTINGS, path, reducedMotion: false }, out);
    expect(prev).toEqual(snapshot);
    stepAnimation(prev, { now: 2000, settings: SETTINGS, path, reducedMotion: false });
    expect(out).toEqual(prev);
  });

  it('two states are two sprites: arc length on and off move differently on the same clock', () => {
    const path = pathOf(WAVE);
    const exact = createAnimationState();
    const uniformU = createAnimationState();
    run(exact, path, 30);
    run(uniformU, path, 30, 16, { ...SETTINGS, arcLength: false });
    expect(exact.clock.timeFraction).toBe(uniformU.clock.timeFraction);
    expect(Math.abs(exact.position.distance - uniformU.position.distance)).toBeGreaterThan(1);
  });

  it("a 'once' run stops at the end of the path with the speed at 0", () => {
    const path = pathOf(WAVE);
    const a = createAnimationState();
    const frames = Math.ceil(path.arc.length / 200 / 0.016) + 5;
    run(a, path, frames, 16, { ...SETTINGS, loop: 'once' });
    expect(a.clock.playing).toBe(false);
    expect(a.clock.finished).toBe(true);
    expectClose(a.position.distance, path.arc.length, 1e-9);
    expect(a.measuredSpeed).toBe(0);
  });

  it('stands still while the page is hidden, and measures the first step after it from itself', () => {
    const path = pathOf(WAVE);
    const a = createAnimationState();
    const last = run(a, path, 5);
    const before = a.position.distance;
    setHidden(a, true);
    run(a, path, 5, 16, SETTINGS, last + 16);
    expect(a.position.distance).toBe(before);
    setHidden(a, false);
    stepAnimation(a, { now: last + 10_000, settings: SETTINGS, path, reducedMotion: false });
    expect(a.position.distance).toBe(before); // a first frame measures no step
  });

  it('a state hidden before its first frame stands still and does not keep the loop running', () => {
    const path = pathOf(WAVE);
    const a = createAnimationState();
    setHidden(a, true); // a page loaded in a background tab
    run(a, path, 10);
    expect(a.clock.playing).toBe(true);
    expect(a.clock.timeFraction).toBe(0);
    expect(isAnimating(a)).toBe(false);
  });

  it('when the path goes away it pauses, rewinds and hides the sprite', () => {
    const a = createAnimationState();
    const last = run(a, pathOf(WAVE), 20);
    run(a, pathOf([], 2), 1, 16, SETTINGS, last + 16);
    expect([a.clock.playing, a.visible, a.shown, a.clock.timeFraction]).toEqual([false, false, false, 0]);
  });

  it('switching arc length off keeps the sprite at the same distance along the path', () => {
    const path = pathOf(WAVE);
    const a = createAnimationState();
    const last = run(a, path, 30);
    const d = a.position.distance;
    setPlaying(a, false);
    stepAnimation(a, { now: last + 16, settings: { ...SETTINGS, arcLength: false }, path, reducedMotion: false });
    expectClose(a.position.distance, d, 1e-9);
  });

  it('restart puts the sprite back at the start keeping pause; the odometer never decreases', () => {
    const path = pathOf(WAVE);
    const a = createAnimationState();
    const last = run(a, path, 30, 16, { ...SETTINGS, loop: 'ping-pong' });
    const odometer = a.pose.odometer;
    setPlaying(a, false);
    restartAnimation(a);
    stepAnimation(a, { now: last + 16, settings: { ...SETTINGS, loop: 'ping-pong' }, path, reducedMotion: false });
    expect(a.clock.playing).toBe(false);
    expect(a.position.distance).toBe(0);
    expect(a.pose.odometer).toBe(odometer);
  });

  it('counts a change of what the motion depends on, so the plots can redraw', () => {
    const path = pathOf(WAVE);
    const a = createAnimationState();
    run(a, path, 3);
    const v = a.motionVersion;
    run(a, path, 3, 16, SETTINGS, 2000);
    expect(a.motionVersion).toBe(v);
    run(a, path, 1, 16, { ...SETTINGS, speed: 300 }, 3000);
    expect(a.motionVersion).toBe(v + 1);
    run(a, pathOf(WAVE, 7), 1, 16, { ...SETTINGS, speed: 300 }, 3100);
    expect(a.motionVersion).toBe(v + 2);
  });
});

/** A straight line of `length` px along +x (cardinal through three collinear points: constant tangent). */
const LINE: Point[] = [
  { x: 0, y: 0 },
  { x: 50, y: 0 },
  { x: 100, y: 0 },
];

describe('stepAnimation: syncing to the settings', () => {
  it('takes a profile whose parameters changed, and keeps one that is equal but a new object', () => {
    const path = pathOf(WAVE);
    const sine = { ...SETTINGS, profile: { kind: 'sine-pieces' as const, k1: 0.2, k2: 0.8 } };
    const a = createAnimationState();
    run(a, path, 3, 16, sine);
    const v = a.motionVersion;
    run(a, path, 1, 16, { ...sine, profile: { kind: 'sine-pieces', k1: 0.2, k2: 0.8 } }, 2000);
    expect(a.motionVersion).toBe(v);
    for (const profile of [
      { kind: 'sine-pieces' as const, k1: 0.3, k2: 0.8 },
      { kind: 'sine-pieces' as const, k1: 0.3, k2: 0.9 },
    ]) {
      run(a, path, 1, 16, { ...SETTINGS, profile }, 3000);
      expect(a.clock.profile).toBe(profile);
    }
    expect(a.motionVersion).toBe(v + 2);
    const parabolic = { ...SETTINGS, profile: { kind: 'parabolic' as const, t1: 0.1, t2: 0.6 } };
    run(a, path, 1, 16, parabolic, 4000);
    const w = a.motionVersion;
    run(a, path, 1, 16, { ...SETTINGS, profile: { kind: 'parabolic', t1: 0.1, t2: 0.6 } }, 5000);
    expect(a.motionVersion).toBe(w);
    run(a, path, 1, 16, { ...SETTINGS, profile: { kind: 'parabolic', t1: 0.2, t2: 0.6 } }, 6000);
    run(a, path, 1, 16, { ...SETTINGS, profile: { kind: 'parabolic', t1: 0.2, t2: 0.7 } }, 7000);
    expect(a.motionVersion).toBe(w + 2);
    run(a, path, 1, 16, { ...SETTINGS, profile: { kind: 'accelerate' } }, 8000);
    run(a, path, 1, 16, { ...SETTINGS, profile: { kind: 'accelerate' } }, 9000);
    expect(a.motionVersion).toBe(w + 3);
  });

  it('takes a new loop mode and a new parameterisation, each counted as a change', () => {
    const path = pathOf(WAVE);
    const a = createAnimationState();
    run(a, path, 3);
    const v = a.motionVersion;
    run(a, path, 1, 16, { ...SETTINGS, loop: 'once' }, 2000);
    expect([a.clock.loop, a.loop, a.motionVersion]).toEqual(['once', 'once', v + 1]);
    run(a, path, 1, 16, { ...SETTINGS, loop: 'once', arcLength: false }, 3000);
    expect([a.arcLength, a.motionVersion]).toEqual([false, v + 2]);
  });

  it('the traversal time is the path length over the target speed', () => {
    const path = pathOf(LINE);
    const a = createAnimationState();
    run(a, path, 2, 16, { ...SETTINGS, speed: 50 });
    expectClose(a.clock.duration, 2000, 1e-9);
  });

  it('switching arc length on keeps the sprite at the same distance along the path', () => {
    const path = pathOf(WAVE);
    const off = { ...SETTINGS, arcLength: false };
    const a = createAnimationState();
    const last = run(a, path, 30, 16, off);
    const d = a.position.distance;
    setPlaying(a, false);
    stepAnimation(a, { now: last + 16, settings: SETTINGS, path, reducedMotion: false });
    expectClose(a.position.distance, d, 1e-9);
    expectClose(a.clock.timeFraction, d / path.arc.length, 1e-12);
  });
});

describe('stepAnimation: play, pause and the readouts', () => {
  it('pausing zeroes the measured speed; playing again shows the sprite; the same value changes nothing', () => {
    const path = pathOf(WAVE);
    const a = createAnimationState();
    run(a, path, 30);
    expect(a.measuredSpeed).toBeGreaterThan(100);
    const lastNow = a.lastNow;
    setPlaying(a, true);
    expect(a.lastNow).toBe(lastNow);
    setPlaying(a, false);
    expect([a.measuredSpeed, a.clock.playing]).toEqual([0, false]);
    expect(Number.isNaN(a.lastNow)).toBe(true);
    const b = createAnimationState();
    setPlaying(b, true);
    expect([b.shown, b.clock.playing]).toEqual([true, true]);
  });

  it('restart while playing keeps playing, shows the sprite and starts a fresh step', () => {
    const path = pathOf(WAVE);
    const a = createAnimationState();
    run(a, path, 30);
    restartAnimation(a);
    expect([a.clock.playing, a.shown, a.headingValid, a.clock.timeFraction]).toEqual([true, true, false, 0]);
    expect(Number.isNaN(a.lastNow)).toBe(true);
  });

  it('is animating only while playing, visible to the user and on a drivable path', () => {
    const path = pathOf(WAVE);
    const a = createAnimationState();
    run(a, path, 2);
    expect(isAnimating(a)).toBe(true);
    setHidden(a, true);
    expect(isAnimating(a)).toBe(false);
    setHidden(a, false);
    expect(isAnimating(a)).toBe(true);
    setPlaying(a, false);
    expect(isAnimating(a)).toBe(false);
  });

  it('reads the heading in degrees and the plots’ time in seconds', () => {
    const a = createAnimationState();
    run(a, pathOf(LINE), 20, 16, { ...SETTINGS, speed: 100 });
    expectClose(a.headingDeg, 0, 1e-9);
    // 18 steps of 16 ms (the first frame decides autoplay, the second sets the reference) on a 1 s traversal.
    expectClose(a.plotTime, 0.288, 1e-9);
    const back = createAnimationState();
    run(back, pathOf([...LINE].reverse()), 20, 16, { ...SETTINGS, speed: 100 });
    expectClose(Math.abs(back.headingDeg), 180, 1e-9);
    expect(back.pose.mirrored).toBe(true);
  });

  it('on the way back the heading turns round and the plots’ time runs back', () => {
    const a = createAnimationState();
    const pingPong = { ...SETTINGS, speed: 100, loop: 'ping-pong' as const };
    run(a, pathOf(LINE), 90, 16, pingPong); // 88 steps: 1.408 s, 0.408 s into the way back
    expect(a.clock.direction).toBe(-1);
    // The turn is smoothed (time constant 50 ms): after 408 ms less than 0.1° of it remains.
    expect(Math.abs(a.headingDeg)).toBeGreaterThan(179.9);
    expect(a.pose.mirrored).toBe(true);
    expectClose(a.plotTime, 1 - 0.408, 1e-9);
    expectClose(a.position.distance, 100 - 40.8, 1e-9);
    // Both ways count, the frame that turns round included: to the end and back.
    expectClose(a.pose.odometer, 140.8, 1e-9);
  });

  it('ping-pong’s turn at the start counts both legs too: to the start and out again', () => {
    const a = createAnimationState();
    const pingPong = { ...SETTINGS, speed: 100, loop: 'ping-pong' as const };
    run(a, pathOf(LINE), 153, 16, pingPong); // 151 steps: 2.416 s, turned at 1 s (mid-frame) and at 2 s (on a frame)
    expect(a.clock.direction).toBe(1);
    expectClose(a.position.distance, 41.6, 1e-9);
    expectClose(a.pose.odometer, 241.6, 1e-9);
  });

  it('a wrap to the start in loop mode is not driven: no odometer for the jump, the speed meter restarts', () => {
    const a = createAnimationState();
    const settings = { ...SETTINGS, speed: 100 };
    const path = pathOf(LINE);
    let now = 1000;
    let wrappedAt = -1;
    for (let k = 0; k < 90; k++, now += 16) {
      const before = a.position.distance;
      stepAnimation(a, { now, settings, path, reducedMotion: false });
      if (a.position.distance < before) wrappedAt = k;
      // From frame 30 the meter's 250 ms window is full; a reset keeps the last reading until it is again.
      if (k >= 30) expectClose(a.measuredSpeed, 100, 2e-3, `speed at frame ${k}`);
    }
    expect(wrappedAt).toBeGreaterThan(0);
    // 88 steps: 140.8 px driven, less the one step that wrapped (not counted: it is a jump).
    expectClose(a.pose.odometer, 140.8 - 1.6, 1e-9);
  });
});

describe('stepAnimation: edges', () => {
  /** Two coincident points: a segment, but no length to drive. */
  const POINT_PAIR: Point[] = [
    { x: 40, y: 40 },
    { x: 40, y: 40 },
  ];

  it('a path of coincident points has segments but no length: not drivable, and arc length toggles safely', () => {
    const path = pathOf(POINT_PAIR);
    expect(path.spline.segmentCount).toBeGreaterThan(0);
    const a = createAnimationState();
    run(a, path, 3);
    expect([a.drivable, a.visible, a.clock.playing]).toEqual([false, false, false]);
    run(a, path, 1, 16, { ...SETTINGS, arcLength: false }, 2000);
    run(a, path, 1, 16, SETTINGS, 3000);
    expect([a.arcLength, a.clock.timeFraction]).toEqual([true, 0]);
  });

  it('a change of speed alone leaves the time fraction exactly where it was', () => {
    const path = pathOf(WAVE);
    const ease = { ...SETTINGS, profile: { kind: 'ease-in-out' as const } };
    const a = createAnimationState();
    const last = run(a, path, 20, 16, ease);
    setPlaying(a, false);
    const time = a.clock.timeFraction;
    stepAnimation(a, { now: last + 16, settings: { ...ease, speed: 321 }, path, reducedMotion: false });
    expect(a.clock.timeFraction).toBe(time);
  });

  it('when the path goes away while playing the measured speed drops to 0', () => {
    const a = createAnimationState();
    const last = run(a, pathOf(WAVE), 30);
    expect(a.measuredSpeed).toBeGreaterThan(100);
    run(a, pathOf([], 2), 1, 16, SETTINGS, last + 16);
    expect(a.measuredSpeed).toBe(0);
  });

  it('the first frame on a new path faces along it at once; later frames turn smoothly', () => {
    const a = createAnimationState();
    const last = run(a, pathOf(LINE), 10);
    expect(a.headingValid).toBe(true);
    run(a, pathOf([], 2), 1, 16, SETTINGS, last + 16);
    const down = pathOf(
      LINE.map((p) => ({ x: p.y, y: p.x })),
      3,
    );
    setPlaying(a, true);
    run(a, down, 1, 16, SETTINGS, last + 32);
    expectClose(a.headingDeg, 90, 1e-9);
  });

  it('heads along a diagonal at its angle (atan2 of the tangent, y down)', () => {
    const a = createAnimationState();
    run(a, pathOf(LINE.map((p) => ({ x: p.x, y: p.x }))), 10);
    expectClose(a.headingDeg, 45, 1e-9);
  });

  it('turns smoothly at a ping-pong end: the frame after the turn is part way round', () => {
    const a = createAnimationState();
    const pingPong = { ...SETTINGS, speed: 100, loop: 'ping-pong' as const };
    const path = pathOf(LINE);
    let now = 1000;
    for (let k = 0; k < 80 && a.clock.direction > 0; k++, now += 16) {
      stepAnimation(a, { now, settings: pingPong, path, reducedMotion: false });
    }
    expect(a.clock.direction).toBe(-1);
    expect(Math.abs(a.headingDeg)).toBeGreaterThan(1);
    expect(Math.abs(a.headingDeg)).toBeLessThan(179);
  });

  it('a sprite not shown (reduced motion, never played) has no drawn heading yet', () => {
    const a = createAnimationState();
    const path = pathOf(WAVE);
    for (let k = 0; k < 5; k++) stepAnimation(a, { now: 1000 + 16 * k, settings: SETTINGS, path, reducedMotion: true });
    expect([a.visible, a.headingValid, a.pose.odometer]).toEqual([false, false, 0]);
  });

  it('while the page is hidden the speed readout keeps its last measurement', () => {
    const path = pathOf(WAVE);
    const a = createAnimationState();
    const last = run(a, path, 30);
    const speed = a.measuredSpeed;
    expect(speed).toBeGreaterThan(100);
    setHidden(a, true);
    run(a, path, 30, 16, SETTINGS, last + 16);
    expect(a.measuredSpeed).toBe(speed);
  });
});

describe('stepAnimation: frames at the turns and frames without time', () => {
  it('counts both legs of a turn at the start that falls inside a frame', () => {
    // 15 ms frames: the turns at 1 s and 2 s both fall mid-frame (16 ms frames put the 2 s turn on a frame).
    const a = createAnimationState();
    const pingPong = { ...SETTINGS, speed: 100, loop: 'ping-pong' as const };
    run(a, pathOf(LINE), 140, 15, pingPong); // 138 steps: 2.07 s, 70 ms forward again after the turn at 2 s
    expect(a.clock.direction).toBe(1);
    expectClose(a.position.distance, 7, 1e-9);
    expectClose(a.pose.odometer, 207, 1e-9);
  });

  it('a repeated frame time changes nothing, going out or coming back: the speed meter keeps its samples', () => {
    const pingPong = { ...SETTINGS, speed: 100, loop: 'ping-pong' as const };
    const path = pathOf(LINE);
    for (const frames of [40, 100]) {
      const a = createAnimationState();
      const last = run(a, path, frames, 16, pingPong);
      const b = createAnimationState();
      copyAnimationState(a, b);
      stepAnimation(a, { now: last, settings: pingPong, path, reducedMotion: false });
      for (const s of [a, b]) stepAnimation(s, { now: last + 16, settings: pingPong, path, reducedMotion: false });
      const what = `${frames} frames, direction ${a.clock.direction}`;
      expect(a.clock.direction, what).toBe(frames === 40 ? 1 : -1);
      expect(a.telemetry, what).toEqual(b.telemetry);
      expect([a.measuredSpeed, a.pose.odometer], what).toEqual([b.measuredSpeed, b.pose.odometer]);
    }
  });
});
