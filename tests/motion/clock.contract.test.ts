import { describe, expect, it } from 'vitest';
import { createPlayback } from '../../src/motion/clock';
import { distanceFraction, inverseDistanceFraction } from '../../src/motion/distanceFraction';
import type { Profile } from '../../src/motion/types';
import { expectClose } from '../helpers/close';

/** A ping-pong clock of 100 ms on its way back, 30 ms into it. */
function onTheWayBack(profile: Profile = { kind: 'accelerate' }) {
  const clock = createPlayback({ duration: 100, loop: 'ping-pong', profile });
  clock.play();
  clock.advance(80);
  clock.advance(50);
  expect(clock.direction).toBe(-1);
  return clock;
}

describe('playback clock: options and readouts', () => {
  it('reads back its options, paused and not finished', () => {
    const profile: Profile = { kind: 'sine-pieces', k1: 0.2, k2: 0.7 };
    const clock = createPlayback({ duration: 2500, profile, loop: 'ping-pong' });
    expect([clock.duration, clock.profile, clock.loop, clock.finished, clock.playing]).toEqual([
      2500,
      profile,
      'ping-pong',
      false,
      false,
    ]);
    const defaults = createPlayback();
    expect([defaults.duration, defaults.profile, defaults.loop]).toEqual([1000, { kind: 'uniform' }, 'loop']);
  });

  it('rejects a duration that is not a number, naming the loop modes in the loop message', () => {
    expect(() => createPlayback({ duration: null as unknown as number })).toThrow(
      'Duration must be a number ≥ 0 ms (Infinity to stand still), got null.',
    );
    expect(() => createPlayback({ duration: '5' as unknown as number })).toThrow(RangeError);
    expect(() => createPlayback({ loop: 'bounce' as 'loop' })).toThrow(
      `Loop mode must be 'once', 'loop' or 'ping-pong', got "bounce".`,
    );
  });

  it('ignores a tick whose timestamp is not finite, keeping the previous reference', () => {
    const clock = createPlayback({ duration: 1000 });
    clock.play();
    clock.tick(0);
    clock.tick(Number.NaN);
    clock.tick(Infinity);
    expect(clock.timeFraction).toBe(0);
    clock.tick(50);
    expectClose(clock.timeFraction, 0.05);
  });
});

describe('playback clock: advancing', () => {
  it('an advance of 0 ms changes nothing, even at the very end of the path', () => {
    for (const loop of ['once', 'loop', 'ping-pong'] as const) {
      const clock = createPlayback({ duration: 1000, loop });
      clock.play();
      clock.seek(1);
      clock.advance(0);
      expect([clock.timeFraction, clock.direction, clock.playing, clock.finished]).toEqual([1, 1, true, false]);
    }
    const empty = createPlayback({ duration: 0, loop: 'once' });
    empty.play();
    empty.advance(0);
    expect([empty.finished, empty.playing]).toEqual([false, true]);
  });

  it("'ping-pong' turns once per odd number of laps in one step: two laps keep the direction", () => {
    const clock = createPlayback({ duration: 40, loop: 'ping-pong' });
    clock.play();
    clock.advance(90); // 2.25 traversals: out, back, and a quarter out again
    expect(clock.direction).toBe(1);
    expectClose(clock.timeFraction, 0.25);
    clock.advance(30); // 3 traversals in all: the end of the way out, turning back
    expect(clock.direction).toBe(-1);
    expectClose(clock.timeFraction, 0);
  });
});

describe('playback clock: changing settings', () => {
  it('a new profile is taken, and the time fraction becomes its inverse at the same place', () => {
    const clock = createPlayback({ duration: 1000, profile: { kind: 'uniform' } });
    clock.play();
    clock.advance(40);
    const profile: Profile = { kind: 'ease-in-out' };
    clock.setProfile(profile);
    expect(clock.profile).toBe(profile);
    expectClose(clock.timeFraction, inverseDistanceFraction(profile, 0.04), 1e-15);
    expectClose(distanceFraction(profile, clock.timeFraction), 0.04, 1e-12);
  });

  it('a new profile on the way back keeps the place and the direction', () => {
    const clock = onTheWayBack();
    const before = clock.distanceFraction;
    clock.setProfile({ kind: 'decelerate' });
    expect(clock.direction).toBe(-1);
    expectClose(clock.distanceFraction, before, 1e-12);
  });

  it('staying in ping-pong on the way back keeps going back', () => {
    const clock = onTheWayBack();
    const time = clock.timeFraction;
    clock.setLoop('ping-pong');
    expect([clock.direction, clock.timeFraction]).toEqual([-1, time]);
  });

  it('a new loop mode while going forwards leaves the time fraction exactly as it was', () => {
    const clock = createPlayback({ duration: 1000, loop: 'ping-pong', profile: { kind: 'ease-in-out' } });
    clock.play();
    clock.advance(37);
    const time = clock.timeFraction;
    clock.setLoop('loop');
    clock.setLoop('once');
    expect([clock.direction, clock.timeFraction]).toEqual([1, time]);
  });

  it("a finished 'once' run is no longer finished under a repeating mode, and stays finished under 'once'", () => {
    const finished = () => {
      const clock = createPlayback({ duration: 100, loop: 'once' });
      clock.play();
      clock.advance(100);
      expect(clock.finished).toBe(true);
      return clock;
    };
    const same = finished();
    same.setLoop('once');
    expect(same.finished).toBe(true);
    for (const loop of ['loop', 'ping-pong'] as const) {
      const clock = finished();
      clock.setLoop(loop);
      expect([clock.finished, clock.playing, clock.timeFraction]).toEqual([false, false, 1]);
      clock.play(); // resumes from the end instead of starting again
      clock.advance(30);
      expectClose(clock.timeFraction, 0.3);
    }
    const notFinished = createPlayback({ duration: 100, loop: 'once' });
    notFinished.setLoop('loop');
    expect(notFinished.finished).toBe(false);
  });
});

describe('playback clock: seeking', () => {
  it('clamps below 0 to the start and rejects NaN', () => {
    const clock = createPlayback({ duration: 100, profile: { kind: 'accelerate' } });
    clock.seek(0.5);
    clock.seek(-0.5);
    expect([clock.timeFraction, clock.distanceFraction]).toEqual([0, 0]);
    expect(() => {
      clock.seek(Number.NaN);
    }).toThrow('The distance fraction must be a number in [0, 1], got NaN.');
  });

  it('on the way back puts the car at the distance fraction, still going back', () => {
    const clock = onTheWayBack();
    clock.seek(0.3);
    expect(clock.direction).toBe(-1);
    expectClose(clock.distanceFraction, 0.3, 1e-12);
  });

  it("after a finished 'once' run the car can be put back on the path and played on from there", () => {
    const clock = createPlayback({ duration: 100, loop: 'once' });
    clock.play();
    clock.advance(100);
    clock.seek(0.5);
    expect([clock.finished, clock.timeFraction]).toEqual([false, 0.5]);
    clock.play();
    clock.advance(10);
    expectClose(clock.timeFraction, 0.6);
  });
});
