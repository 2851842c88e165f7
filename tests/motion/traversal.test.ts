import { describe, expect, it } from 'vitest';
import {
  FRAME_RATES,
  LOOP_MODES,
  createTraversal,
  sampleTraversal,
  distanceFraction,
  pathPosition,
  traversalDuration,
  traversalFrameCount,
  type DrivenPath,
  type MotionSettings,
} from '../../src/motion';
import { createSpline, parameterize, type Point } from '../../src/spline';
import { expectClose } from '../helpers/close';

const WAVE: Point[] = [
  { x: 0, y: 0 },
  { x: 100, y: 40 },
  { x: 220, y: -30 },
  { x: 300, y: 60 },
  { x: 420, y: 10 },
];

function pathOf(points: readonly Point[]): DrivenPath {
  const spline = createSpline(points, { kind: 'cardinal' });
  return { spline, arc: parameterize(spline), version: 1 };
}

const UNIFORM: MotionSettings = { speed: 200, profile: { kind: 'uniform' }, loop: 'loop', arcLength: true };

describe('traversalDuration and traversalFrameCount', () => {
  it('a path without length takes no time; a once run still has its one frame', () => {
    expect(traversalDuration(UNIFORM, 0)).toBe(0);
    expect(traversalFrameCount({ ...UNIFORM, loop: 'once' }, 0, 24)).toBe(1);
    expect(traversalFrameCount(UNIFORM, 0, 24)).toBe(1);
  });

  it('refuses a frame rate that is not > 0', () => {
    expect(() => traversalFrameCount(UNIFORM, 1, 0)).toThrow(RangeError);
    expect(() => traversalFrameCount(UNIFORM, 1, Number.NaN)).toThrow(RangeError);
  });

  it('one traversal is the length over the speed, there and back for ping-pong', () => {
    expectClose(traversalDuration(UNIFORM, 500), 2.5);
    expectClose(traversalDuration({ ...UNIFORM, loop: 'once' }, 500), 2.5);
    expectClose(traversalDuration({ ...UNIFORM, loop: 'ping-pong' }, 500), 5);
  });

  it('loop and ping-pong stop before the frame that repeats the first; once adds the arrival', () => {
    expect(traversalFrameCount(UNIFORM, 3, 30)).toBe(90);
    expect(traversalFrameCount({ ...UNIFORM, loop: 'ping-pong' }, 3, 30)).toBe(90);
    expect(traversalFrameCount({ ...UNIFORM, loop: 'once' }, 3, 30)).toBe(91);
    expect(traversalFrameCount(UNIFORM, 3.01, 30)).toBe(91);
    expect(traversalFrameCount({ ...UNIFORM, loop: 'once' }, 3.01, 30)).toBe(92);
  });
});

describe('createTraversal', () => {
  it('refuses an empty path and frames out of order', () => {
    expect(() => createTraversal(UNIFORM, pathOf([]), 24)).toThrow(/no path/);
    expect(() => createTraversal(UNIFORM, pathOf([{ x: 1, y: 1 }]), 24)).toThrow(RangeError);
    const tr = createTraversal(UNIFORM, pathOf(WAVE), 24);
    tr.frame(0);
    expect(() => tr.frame(2)).toThrow(/in order/);
  });

  it('frame k is the sprite at t = k / fps exactly: the profile at k / fps over the traversal time', () => {
    const path = pathOf(WAVE);
    const profile = { kind: 'ease-in-out' } as const;
    for (const fps of FRAME_RATES) {
      const tr = createTraversal({ ...UNIFORM, profile }, path, fps);
      const D = path.arc.length / UNIFORM.speed;
      for (let k = 0; k < tr.count; k++) {
        const f = tr.frame(k);
        const expected = pathPosition(path.arc, path.spline, true, distanceFraction(profile, k / fps / D));
        expectClose(f.pose.x, expected.x, 1e-9, `${fps} fps frame ${k} x`);
        expectClose(f.pose.y, expected.y, 1e-9, `${fps} fps frame ${k} y`);
      }
    }
  });
});

describe('sampleTraversal', () => {
  const path = pathOf(WAVE);
  const L = path.arc.length;

  it('covers exactly one traversal for once, loop and ping-pong', () => {
    for (const loop of LOOP_MODES) {
      const k = sampleTraversal({ ...UNIFORM, loop }, path, 30);
      const T = (loop === 'ping-pong' ? 2 : 1) * (L / UNIFORM.speed);
      expectClose(k.duration, T);
      expectClose(k.t[0]!, 0);
      expectClose(k.s[0]!, 0, 1e-9);
      const last = k.t.length - 1;
      expect(k.t.length).toBe(traversalFrameCount({ ...UNIFORM, loop }, T, 30));
      for (let i = 0; i <= last; i++) expectClose(k.t[i]!, i / 30);
      if (loop === 'once') {
        // The last row is at or after the end and shows the sprite arrived; the one before had not.
        expect(k.t[last]!).toBeGreaterThanOrEqual(T - 1e-9);
        expect(k.t[last - 1]!).toBeLessThan(T);
        expectClose(k.s[last]!, L, 1e-9);
      } else {
        // The next frame would be the first again: every row is within the traversal.
        expect(k.t[last]!).toBeLessThan(T);
        expect(k.t[last]! + 1 / 30).toBeGreaterThanOrEqual(T - 1e-9);
      }
      if (loop === 'ping-pong') {
        // There and back: it reaches the far end near the middle and comes most of the way back.
        const far = Math.max(...k.s);
        expect(far).toBeGreaterThan(L - UNIFORM.speed / 30);
        expect(k.s[last]!).toBeLessThan(UNIFORM.speed / 30 + 1e-9);
      }
    }
  });

  it('under uniform motion the speed between rows is the target speed to 1%', () => {
    for (const loop of LOOP_MODES) {
      for (const fps of FRAME_RATES) {
        const k = sampleTraversal({ ...UNIFORM, loop, speed: 150 }, path, fps);
        for (let i = 1; i < k.t.length; i++) {
          const dt = k.t[i]! - k.t[i - 1]!;
          // Rows that straddle an end of the path (ping-pong's turn, once's arrival) are not uniform.
          const straddles = k.s[i]! >= L - 1e-9 || k.s[i - 1]! >= L - 150 * dt;
          if (straddles) continue;
          const along = Math.abs(k.s[i]! - k.s[i - 1]!) / dt;
          const chord = Math.hypot(k.x[i]! - k.x[i - 1]!, k.y[i]! - k.y[i - 1]!) / dt;
          expectClose(along, 150, 0.01, `${loop} ${fps} fps row ${i} speed along the path`);
          expectClose(chord, 150, 0.01, `${loop} ${fps} fps row ${i} speed from x, y`);
          expectClose(k.speed[i]!, 150, 1e-6, `${loop} ${fps} fps row ${i} speed column`);
        }
      }
    }
  });

  it('a profile changes the speed between rows but keeps the average at the target', () => {
    const k = sampleTraversal({ ...UNIFORM, loop: 'once', profile: { kind: 'ease-in-out' } }, path, 60);
    expect(k.speed[0]!).toBeLessThan(1e-6 * UNIFORM.speed);
    const mid = Math.floor(k.t.length / 2);
    expect(k.speed[mid]!).toBeGreaterThan(1.2 * UNIFORM.speed);
    // The mean of ds/dt over the traversal is the target speed (trapezoid rule over the rows).
    let sum = 0;
    let lastInside = k.t.length - 1;
    while (k.t[lastInside]! > k.duration) lastInside--;
    for (let i = 1; i <= lastInside; i++) sum += ((k.speed[i]! + k.speed[i - 1]!) / 2) * (k.t[i]! - k.t[i - 1]!);
    const tail = k.duration - k.t[lastInside]!;
    expectClose((sum + tail * k.speed[lastInside]!) / k.duration, UNIFORM.speed, 1e-3);
    // Once arrived, the sprite stands still.
    if (k.t[k.t.length - 1]! > k.duration + 1e-9) expect(k.speed[k.t.length - 1]).toBe(0);
  });

  it('headings are the panel convention and the mirror follows a leftward heading', () => {
    const back = pathOf([...WAVE].reverse());
    const k = sampleTraversal({ ...UNIFORM, loop: 'once' }, back, 30);
    for (let i = 0; i < k.t.length; i++) {
      expect(k.angle[i]!).toBeGreaterThan(-180);
      expect(k.angle[i]!).toBeLessThanOrEqual(180);
      // Driving right to left: heading near ±180°, mirrored.
      expect(Math.abs(k.angle[i]!)).toBeGreaterThan(90);
      expect(k.mirrored[i]).toBe(1);
    }
    const fwd = sampleTraversal({ ...UNIFORM, loop: 'once' }, path, 30);
    expect(Array.from(fwd.mirrored).every((m) => m === 0)).toBe(true);
  });
});
