import { describe, expect, it } from 'vitest';
import { createPlayback, distanceFraction, type Profile } from '../../src/motion';
import { plotTimeFraction } from '../../src/motion/plotTimeFraction';
import { expectClose } from '../helpers/close';

const PROFILES: readonly Profile[] = [
  { kind: 'uniform' },
  { kind: 'accelerate' },
  { kind: 'ease-in-out' },
  { kind: 'sine-pieces', k1: 0.2, k2: 0.7 },
];

describe('the plots marker time', () => {
  it('is the clock time fraction at the ends and going forward', () => {
    for (const profile of PROFILES) {
      for (const t of [0, 0.3, 1]) expect(plotTimeFraction(profile, t, 1)).toBe(t);
    }
  });

  it("puts the s(t) marker at the car's distance on ping-pong's way back, for every profile", () => {
    for (const profile of PROFILES) {
      const clock = createPlayback({ duration: 1000, profile, loop: 'ping-pong', maxStepMs: 1000 });
      clock.play();
      clock.advance(1000 + 250); // a quarter of the way back
      expect(clock.direction).toBe(-1);
      const t = plotTimeFraction(profile, clock.timeFraction, clock.direction);
      expectClose(distanceFraction(profile, t), clock.distanceFraction, 1e-6);
      // Not the forward reading, which would show the mirror image of where the car is.
      expect(Math.abs(distanceFraction(profile, clock.timeFraction) - clock.distanceFraction)).toBeGreaterThan(0.1);
    }
  });

  it('is 1 − t on the way back for the uniform profile', () => {
    expectClose(plotTimeFraction({ kind: 'uniform' }, 0.25, -1), 0.75, 1e-9);
  });
});
