import { bench, describe } from 'vitest';
import { createAnimationState, stepAnimation, type MotionSettings } from '../src/motion';
import { createSpline, parameterize, type Point } from '../src/spline';
import { seededRandom } from '../tests/helpers/random';

// One frame's update on the benchmark's 1,000-point path: the cost of stepAnimation (clock, position by
// arc length, heading, odometer, telemetry), without any drawing. Run with `npm run bench`.
const random = seededRandom(20260213);
const POINTS: Point[] = Array.from({ length: 1000 }, () => ({ x: random() * 1920, y: random() * 1080 }));

describe('animation, 1,000 control points', () => {
  const spline = createSpline(POINTS, { kind: 'cardinal' });
  const path = { spline, arc: parameterize(spline), version: 1 };
  for (const arcLength of [true, false]) {
    const settings: MotionSettings = { speed: 200, profile: { kind: 'ease-in-out' }, loop: 'ping-pong', arcLength };
    const state = createAnimationState();
    const input = { now: 0, settings, path, reducedMotion: false };
    bench(`stepAnimation, one 16 ms frame, arc length ${arcLength ? 'on' : 'off'}`, () => {
      input.now += 16;
      stepAnimation(state, input);
    });
  }
});
