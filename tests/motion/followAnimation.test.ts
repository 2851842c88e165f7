import { describe, expect, it } from 'vitest';
import {
  createAnimationState,
  followAnimation,
  restartAnimation,
  setHidden,
  setPlaying,
  startFollowing,
  stepAnimation,
  type AnimationState,
  type DrivenPath,
  type MotionSettings,
} from '../../src/motion';
import { createSpline, parameterize, type Point } from '../../src/spline';
import { expectClose } from '../helpers/close';

/** Unevenly spaced points: equal steps of u are far from equal steps of distance here. */
const UNEVEN: Point[] = [
  { x: 0, y: 0 },
  { x: 30, y: 10 },
  { x: 400, y: -20 },
  { x: 430, y: 40 },
  { x: 800, y: 0 },
];

function pathOf(points: readonly Point[], version = 1): DrivenPath {
  const spline = createSpline(points, { kind: 'cardinal' });
  return { spline, arc: parameterize(spline), version };
}

const EXACT: MotionSettings = { speed: 200, profile: { kind: 'uniform' }, loop: 'loop', arcLength: true };
const UNIFORM_U: MotionSettings = { ...EXACT, arcLength: false };

/** One frame: the follower keeps time with the leader, then both are stepped at `now`. */
function frame(leader: AnimationState, follower: AnimationState, path: DrivenPath, now: number): void {
  followAnimation(leader, follower);
  stepAnimation(leader, { now, settings: EXACT, path, reducedMotion: false });
  stepAnimation(follower, { now, settings: UNIFORM_U, path, reducedMotion: false });
}

describe('followAnimation', () => {
  it('with no path, the follower shows nothing, like its leader', () => {
    const leader = createAnimationState();
    const follower = createAnimationState();
    const empty = pathOf([]);
    for (let k = 0; k < 3; k++) frame(leader, follower, empty, 1000 + 16 * k);
    expect([follower.visible, leader.visible]).toEqual([false, false]);
  });

  it('keeps the same clock: the follower moves by equal steps of u while the leader moves by equal distances', () => {
    const path = pathOf(UNEVEN);
    const leader = createAnimationState();
    const follower = createAnimationState();
    const segments = path.spline.segmentCount;
    const us: number[] = [];
    const distances: number[] = [];
    for (let k = 0; k < 40; k++) {
      frame(leader, follower, path, 1000 + 20 * k);
      expect(follower.clock.timeFraction).toBe(leader.clock.timeFraction);
      us.push(follower.where.segment + follower.where.u);
      distances.push(leader.position.distance);
    }
    const duration = (path.arc.length / 200) * 1000;
    // 20 ms frames: each step of u is segments · 20 / duration; each step of distance is 200 px/s · 20 ms.
    for (let k = 2; k < us.length; k++) {
      expectClose(us[k]! - us[k - 1]!, (segments * 20) / duration, 1e-9, `u step ${k}`);
      expectClose(distances[k]! - distances[k - 1]!, 4, 1e-6, `distance step ${k}`);
    }
    // Equal steps of u are not equal distances on these points.
    expect(follower.position.distance).not.toBeCloseTo(leader.position.distance, 0);
  });

  it('its average speed over a traversal is the target: it covers the length in the leader’s lap time', () => {
    const path = pathOf(UNEVEN);
    const once: MotionSettings = { ...UNIFORM_U, loop: 'once' };
    const leader = createAnimationState();
    const follower = createAnimationState();
    const duration = (path.arc.length / 200) * 1000;
    const step = (now: number): void => {
      followAnimation(leader, follower);
      stepAnimation(leader, { now, settings: { ...EXACT, loop: 'once' }, path, reducedMotion: false });
      stepAnimation(follower, { now, settings: once, path, reducedMotion: false });
    };
    step(0);
    let now = 0;
    let quarter = Number.NaN;
    // 10 ms frames (under the clock's 100 ms clamp) until the lap ends.
    while (follower.clock.playing && now < 2 * duration) {
      now += 10;
      step(now);
      if (Number.isNaN(quarter) && now >= duration / 4) quarter = follower.position.distance;
    }
    expect(follower.clock.finished).toBe(true);
    expect(leader.clock.finished).toBe(true);
    expectClose(follower.position.distance, path.arc.length, 1e-9, 'end of the lap');
    // Both laps took the clock's duration (from the frame after Play, which measures no step, to the frame
    // that crossed the end): average = length / duration = the target.
    expectClose(follower.clock.duration, duration, 1e-12, 'lap time');
    expect(now - 10).toBeGreaterThanOrEqual(duration);
    expect(now - 20).toBeLessThan(duration);
    expectClose(path.arc.length / (follower.clock.duration / 1000), 200, 1e-12, 'average speed');
    // … while not moving at the target at every instant: a quarter of the time (the second point, u = 1 of
    // 4 segments) is far from a quarter of the distance.
    expect(Math.abs(quarter - path.arc.length / 4)).toBeGreaterThan(0.1 * path.arc.length);
  });

  it('pauses, hides and restarts with the leader', () => {
    const path = pathOf(UNEVEN);
    const leader = createAnimationState();
    const follower = createAnimationState();
    frame(leader, follower, path, 0);
    frame(leader, follower, path, 100);
    setPlaying(leader, false);
    frame(leader, follower, path, 200);
    expect(follower.clock.playing).toBe(false);
    expect(follower.measuredSpeed).toBe(0);
    const at = follower.where.u;
    frame(leader, follower, path, 300);
    expect(follower.where.u).toBe(at);
    setPlaying(leader, true);
    setHidden(leader, true);
    frame(leader, follower, path, 400);
    expect(follower.hidden).toBe(true);
    setHidden(leader, false);
    restartAnimation(leader);
    frame(leader, follower, path, 500);
    expect(follower.clock.timeFraction).toBe(leader.clock.timeFraction);
    expect(follower.where.segment).toBe(0);
  });

  it('startFollowing makes the move to the leader a jump: no odometer and a fresh heading', () => {
    const path = pathOf(UNEVEN);
    const leader = createAnimationState();
    const follower = createAnimationState();
    frame(leader, follower, path, 0);
    for (let k = 1; k < 50; k++) {
      followAnimation(leader, leader); // only the leader runs: the follower is left behind
      stepAnimation(leader, { now: 20 * k, settings: EXACT, path, reducedMotion: false });
    }
    const odometer = follower.pose.odometer;
    startFollowing(follower);
    frame(leader, follower, path, 1000);
    expect(follower.pose.odometer).toBe(odometer);
    expect(follower.clock.timeFraction).toBe(leader.clock.timeFraction);
  });
});

describe('followAnimation: the follower’s own readouts', () => {
  it('measures its own speed while following, and reads 0 once the leader pauses', () => {
    const path = pathOf(UNEVEN);
    const leader = createAnimationState();
    const follower = createAnimationState();
    let now = 1000;
    for (let k = 0; k < 40; k++, now += 16) frame(leader, follower, path, now);
    expect(follower.measuredSpeed).toBeGreaterThan(0);
    setPlaying(leader, false);
    followAnimation(leader, follower);
    expect([follower.clock.playing, follower.measuredSpeed]).toEqual([false, 0]);
  });

  it('after startFollowing the next frame faces along the path at once', () => {
    const path = pathOf(UNEVEN);
    const leader = createAnimationState();
    const follower = createAnimationState();
    let now = 1000;
    for (let k = 0; k < 20; k++, now += 16) frame(leader, follower, path, now);
    follower.heading.heading = 3; // turned well away from the path
    startFollowing(follower);
    frame(leader, follower, path, now);
    expect(follower.headingValid).toBe(true);
    const t = follower.position;
    expectClose(follower.heading.heading, Math.atan2(t.ty, t.tx), 1e-9);
  });
});
