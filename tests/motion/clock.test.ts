import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createPlayback, durationFor } from '../../src/motion/clock';
import { distanceFraction } from '../../src/motion/distanceFraction';
import type { Profile } from '../../src/motion/types';
import { expectClose } from '../helpers/close';
import { LOOP_MODES } from '../../src/motion/types';

describe('durationFor', () => {
  it('is length / speed in ms, 0 for no length, and rejects a speed that is not positive', () => {
    expect(durationFor(0, 200)).toBe(0);
    expectClose(durationFor(500, 200), 2500);
    expect(() => durationFor(500, 0)).toThrow(/Speed/);
    expect(() => durationFor(-1, 10)).toThrow(/length/);
    expect(() => durationFor(Number.NaN, 10)).toThrow(RangeError);
  });
});

describe('playback clock', () => {
  it('starts paused at the start and does not move until played', () => {
    const clock = createPlayback({ duration: 1000 });
    clock.advance(50);
    clock.tick(0);
    clock.tick(50);
    expect([clock.playing, clock.timeFraction, clock.distanceFraction, clock.direction]).toEqual([false, 0, 0, 1]);
  });

  it('rejects bad options with a RangeError naming them', () => {
    expect(() => createPlayback({ duration: -1 })).toThrow(/Duration/);
    expect(() => createPlayback({ loop: 'bounce' as 'loop' })).toThrow(/Loop mode/);
    expect(() => createPlayback({ profile: { kind: 'parabolic', t1: 0.7, t2: 0.3 } })).toThrow(/t1 ≤ t2/);
    expect(() => createPlayback({ maxStepMs: 0 })).toThrow(/maxStepMs/);
    expect(() => {
      createPlayback().setDuration(Number.NaN);
    }).toThrow(RangeError);
  });

  it('the first tick after play sets the reference; later ticks advance by real elapsed time', () => {
    const clock = createPlayback({ duration: 1000, loop: 'once' });
    clock.play();
    clock.tick(5000);
    expect(clock.timeFraction).toBe(0);
    clock.tick(5016);
    clock.tick(5050);
    expectClose(clock.timeFraction, 0.05);
  });

  it('is frame-rate independent: 30, 60 and 144 Hz reach the same place', () => {
    const at = (hz: number): number => {
      const clock = createPlayback({ duration: 4000, profile: { kind: 'ease-in-out' }, loop: 'once' });
      clock.play();
      for (let k = 0; k <= 1.5 * hz; k++) clock.tick((1000 * k) / hz);
      return clock.distanceFraction;
    };
    expectClose(at(60), at(30), 1e-12);
    expectClose(at(144), at(30), 1e-12);
    expectClose(at(60), distanceFraction({ kind: 'ease-in-out' }, 1.5 / 4), 1e-12);
  });

  it('clamps a gap over 100 ms (a hidden tab) to 100 ms', () => {
    const clock = createPlayback({ duration: 10_000 });
    clock.play();
    clock.tick(0);
    clock.tick(60_000);
    expectClose(clock.timeFraction, 0.01);
    clock.advance(5000);
    expectClose(clock.timeFraction, 0.02);
    clock.advance(-30);
    expectClose(clock.timeFraction, 0.02);
  });

  it('pause stops time; play resumes without counting the paused time', () => {
    const clock = createPlayback({ duration: 1000 });
    clock.play();
    clock.tick(0);
    clock.tick(50);
    clock.pause();
    clock.tick(80);
    clock.tick(90);
    clock.play();
    clock.tick(10_000);
    clock.tick(10_050);
    expectClose(clock.timeFraction, 0.1);
    clock.toggle();
    expect(clock.playing).toBe(false);
    clock.toggle();
    expect(clock.playing).toBe(true);
  });

  it("'once' stops at the end, and play then starts again from the start", () => {
    const clock = createPlayback({ duration: 200, loop: 'once' });
    clock.play();
    for (let k = 0; k < 5; k++) clock.advance(60);
    expect([clock.playing, clock.finished, clock.timeFraction, clock.distanceFraction]).toEqual([false, true, 1, 1]);
    clock.play();
    expect([clock.playing, clock.finished, clock.timeFraction]).toEqual([true, false, 0]);
  });

  it("'loop' wraps to the start keeping the remainder", () => {
    const clock = createPlayback({ duration: 200, loop: 'loop' });
    clock.play();
    clock.advance(90);
    clock.advance(90);
    clock.advance(90);
    expectClose(clock.timeFraction, 70 / 200);
    expect([clock.playing, clock.direction]).toEqual([true, 1]);
  });

  it("'ping-pong' comes back along the path with the same profile, then turns forwards again", () => {
    const profile: Profile = { kind: 'accelerate' };
    const clock = createPlayback({ duration: 200, loop: 'ping-pong', profile });
    clock.play();
    for (let k = 0; k < 5; k++) clock.advance(50); // 250 ms: 50 ms into the way back
    expect(clock.direction).toBe(-1);
    expectClose(clock.timeFraction, 0.25);
    expectClose(clock.distanceFraction, 1 - distanceFraction(profile, 0.25));
    for (let k = 0; k < 4; k++) clock.advance(50); // 450 ms: forwards again
    expect(clock.direction).toBe(1);
    expectClose(clock.distanceFraction, distanceFraction(profile, 0.25));
  });

  it('the position is continuous across a ping-pong turn (no jump at the end)', () => {
    const clock = createPlayback({ duration: 1000, loop: 'ping-pong', profile: { kind: 'uniform' } });
    clock.play();
    let previous = clock.distanceFraction;
    for (let k = 0; k < 200; k++) {
      clock.advance(16);
      expect(Math.abs(clock.distanceFraction - previous)).toBeLessThanOrEqual(0.016 + 1e-12);
      previous = clock.distanceFraction;
    }
  });

  it('changing the duration (speed or path length) keeps the distance fraction, then moves at the new rate', () => {
    const clock = createPlayback({ duration: 1000, profile: { kind: 'ease-in-out' } });
    clock.play();
    clock.advance(40);
    const before = clock.distanceFraction;
    clock.setDuration(3000);
    expect(clock.distanceFraction).toBe(before);
    clock.advance(30);
    expectClose(clock.timeFraction, 0.04 + 0.01);
  });

  it('changing the profile while playing keeps the distance fraction (the profile is inverted)', () => {
    const profiles: Profile[] = [
      { kind: 'uniform' },
      { kind: 'accelerate' },
      { kind: 'decelerate' },
      { kind: 'ease-in-out' },
      { kind: 'sine-pieces', k1: 0.3, k2: 0.6 },
      { kind: 'parabolic', t1: 0.1, t2: 0.9 },
    ];
    fc.assert(
      fc.property(
        fc.array(fc.tuple(fc.integer({ min: 0, max: profiles.length - 1 }), fc.integer({ min: 1, max: 400 })), {
          minLength: 1,
          maxLength: 12,
        }),
        fc.constantFrom(...LOOP_MODES),
        (steps, loop) => {
          const clock = createPlayback({ duration: 1500, loop });
          clock.play();
          for (const [i, dt] of steps) {
            clock.advance(dt);
            const before = clock.distanceFraction;
            clock.setProfile(profiles[i]!);
            expectClose(clock.distanceFraction, before, 1e-12);
          }
        },
      ),
      { seed: 23, numRuns: 200 },
    );
  });

  it('leaving ping-pong on the way back turns forwards at the same place', () => {
    const clock = createPlayback({ duration: 100, loop: 'ping-pong', profile: { kind: 'decelerate' } });
    clock.play();
    clock.advance(80);
    clock.advance(50);
    expect(clock.direction).toBe(-1);
    const before = clock.distanceFraction;
    clock.setLoop('loop');
    expect(clock.direction).toBe(1);
    expectClose(clock.distanceFraction, before, 1e-12);
  });

  it('restart goes back to the start, forwards, playing; seek puts the car at a distance fraction', () => {
    const clock = createPlayback({ duration: 100, loop: 'ping-pong', profile: { kind: 'accelerate' } });
    clock.play();
    clock.advance(99);
    clock.advance(30);
    clock.restart();
    expect([clock.playing, clock.timeFraction, clock.direction, clock.distanceFraction]).toEqual([true, 0, 1, 0]);
    clock.seek(0.3);
    expectClose(clock.distanceFraction, 0.3, 1e-12);
    clock.seek(7);
    expectClose(clock.distanceFraction, 1, 1e-12);
  });

  it('a path without length: once finishes at once, loops stay put; Infinity (speed 0) stands still', () => {
    const once = createPlayback({ duration: 0, loop: 'once' });
    once.play();
    once.advance(16);
    expect(once.finished).toBe(true);
    const loop = createPlayback({ duration: 0, loop: 'loop' });
    loop.play();
    loop.advance(16);
    expect([loop.timeFraction, loop.playing]).toEqual([0, true]);
    const still = createPlayback({ duration: Infinity });
    still.play();
    still.advance(50);
    expect(still.timeFraction).toBe(0);
  });
});
