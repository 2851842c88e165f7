import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { headingIn, updateHeading, wrapAngle, type HeadingState } from '../../src/motion/heading';
import { newArcPoint, parameterize } from '../../src/spline/parameterize';
import { createSpline } from '../../src/spline/createSpline';
import { expectClose } from '../helpers/close';
import { handSpline, seededRandom } from '../helpers/cubicSpline';

const DEG = Math.PI / 180;

/** Runs updateHeading over tangent directions (rad) at a fixed frame time, counting mirror changes. */
function drive(
  angles: readonly number[],
  dtMs = 1000 / 60,
  smoothing = true,
): { states: HeadingState[]; flips: number } {
  const states: HeadingState[] = [];
  let state: HeadingState | null = null;
  let flips = 0;
  for (const a of angles) {
    const next: HeadingState = updateHeading(state, Math.cos(a), Math.sin(a), dtMs, { smoothing });
    if (state && next.mirrored !== state.mirrored) flips++;
    states.push(next);
    state = next;
  }
  return { states, flips };
}

describe('wrapAngle', () => {
  it('maps into (−π, π]', () => {
    expect(wrapAngle(Math.PI)).toBe(Math.PI);
    expect(wrapAngle(-Math.PI)).toBe(Math.PI);
    expectClose(wrapAngle(3 * Math.PI), Math.PI, 1e-15);
    expectClose(wrapAngle(-0.5 - 4 * Math.PI), -0.5, 1e-14);
  });
});

describe('updateHeading', () => {
  it('a zero or non-finite tangent on the first frame gives heading 0, unmirrored', () => {
    expect(updateHeading(null, 0, 0, 16)).toEqual({ heading: 0, angle: 0, mirrored: false, target: 0 });
    expect(updateHeading(null, Number.NaN, 1, 16).heading).toBe(0);
  });

  it('rejects a hysteresis outside [0, π/2) or a turn time that is not positive', () => {
    expect(() => updateHeading(null, 1, 0, 16, { hysteresis: Math.PI / 2 })).toThrow(/hysteresis/);
    expect(() => updateHeading(null, 1, 0, 16, { turnTimeMs: 0 })).toThrow(/Turn time/);
  });

  it('heading left mirrors the sprite and keeps it upright (rotation within ±90° + band)', () => {
    const left = updateHeading(null, -1, 0.2, 16);
    expect(left.mirrored).toBe(true);
    expectClose(left.angle, wrapAngle(Math.atan2(0.2, -1) - Math.PI), 1e-15);
    expect(Math.abs(left.angle)).toBeLessThan(Math.PI / 2);
    expect(updateHeading(null, 1, 0.2, 16).mirrored).toBe(false);
  });

  it('a vertical line with ±3° noise never changes the mirror (both directions, smoothing on and off)', () => {
    const rand = seededRandom(42);
    for (const base of [90 * DEG, -90 * DEG]) {
      for (const smoothing of [true, false]) {
        const angles = Array.from({ length: 2000 }, () => base + (rand() * 2 - 1) * 3 * DEG);
        expect(drive(angles, 1000 / 60, smoothing).flips).toBe(0);
      }
    }
  });

  it('a circle driven once through the arc-length table changes the mirror exactly twice', () => {
    const points = Array.from({ length: 16 }, (_, i) => ({
      x: 300 * Math.cos((2 * Math.PI * i) / 16),
      y: 300 * Math.sin((2 * Math.PI * i) / 16),
    }));
    const arc = parameterize(createSpline(points, { kind: 'cardinal', closed: true }));
    const out = newArcPoint();
    for (const smoothing of [true, false]) {
      let state: HeadingState | null = null;
      let flips = 0;
      const steps = Math.ceil(arc.length / (400 / 60));
      for (let k = 0; k <= steps; k++) {
        const p = arc.at((k / steps) * arc.length, out);
        const next: HeadingState = updateHeading(state, p.tx, p.ty, 1000 / 60, { smoothing });
        if (state && next.mirrored !== state.mirrored) flips++;
        state = next;
      }
      expect(flips).toBe(2);
    }
  });

  it('a path that reverses through a cusp holds its heading through the zero-speed point', () => {
    // (t², t³), t = 2u − 1: arrives heading −x, stops at the cusp, leaves heading +x.
    const arc = parameterize(handSpline([0, 4, -4, 1, 8, -12, 6, -1]));
    const half = arc.distanceAt(0, 0.5);
    const out = newArcPoint();
    for (const smoothing of [true, false]) {
      const states: HeadingState[] = [];
      let state: HeadingState | null = null;
      for (let k = 0; k <= 60; k++) {
        const p = arc.at(half * (k / 30), out);
        if (k === 30) expect([p.tx, p.ty]).toEqual([0, 0]);
        state = updateHeading(state, p.tx, p.ty, 1000 / 60, { smoothing });
        states.push(state);
      }
      const [before, at] = [states[29]!, states[30]!];
      expect(Number.isFinite(at.heading)).toBe(true);
      expect(at.target).toBe(before.target);
      if (!smoothing) expect(at.heading).toBe(before.heading);
      else expectClose(at.heading, before.heading, 0.05);
      expect(at.mirrored).toBe(before.mirrored);
      // It arrived heading left (mirrored) and afterwards turns round to head right, along (2, 3) at the end.
      expect(before.mirrored).toBe(true);
      expect(states[60]!.mirrored).toBe(false);
      expectClose(states[60]!.heading, Math.atan2(3, 2), smoothing ? 0.1 : 1e-12);
    }
  });

  it('turn smoothing goes the short way across ±180°, never through 0', () => {
    let state = updateHeading(null, Math.cos(170 * DEG), Math.sin(170 * DEG), 16);
    for (let k = 0; k < 30; k++) {
      state = updateHeading(state, Math.cos(-170 * DEG), Math.sin(-170 * DEG), 16);
      expect(Math.abs(state.heading)).toBeGreaterThanOrEqual(170 * DEG - 1e-12);
    }
    expectClose(state.heading, -170 * DEG, 1e-3);
  });

  it('smoothing is frame-rate independent: the same time at 30, 60 or 240 Hz turns as far', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        fc.double({ min: -3, max: 3, noNaN: true }),
        (from, turn) => {
          const to = from + turn;
          const run = (hz: number): number => {
            let s = updateHeading(null, Math.cos(from), Math.sin(from), 0);
            for (let k = 0; k < hz / 10; k++) s = updateHeading(s, Math.cos(to), Math.sin(to), 1000 / hz);
            return s.heading;
          };
          expectClose(wrapAngle(run(30) - run(60)), 0, 1e-9);
          expectClose(wrapAngle(run(240) - run(60)), 0, 1e-9);
        },
      ),
      { seed: 8, numRuns: 100 },
    );
  });

  it('without smoothing the heading is the tangent direction; out may be the previous state', () => {
    const state = updateHeading(null, 1, 0, 16);
    const same = updateHeading(state, 0, -2, 16, { smoothing: false }, state);
    expect(same).toBe(state);
    expectClose(same.heading, -Math.PI / 2, 1e-15);
  });
});

describe('updateHeading at its edges', () => {
  it('accepts a hysteresis of 0 and rejects a negative one', () => {
    expect(updateHeading(null, 1, 0, 16, { hysteresis: 0 }).heading).toBe(0);
    expect(() => updateHeading(null, 1, 0, 16, { hysteresis: -0.01 })).toThrow(/hysteresis/);
  });

  it('smooths by default: one frame turns only part of the way, by 1 − e^(−dt/τ)', () => {
    const start = updateHeading(null, 1, 0, 16);
    const next = updateHeading(start, Math.cos(1), Math.sin(1), 50);
    expectClose(next.heading, 1 - Math.exp(-1), 1e-12);
    const slower = updateHeading(start, Math.cos(1), Math.sin(1), 50, { turnTimeMs: 100 });
    expectClose(slower.heading, 1 - Math.exp(-0.5), 1e-12);
  });

  it('no time or negative time does not turn at all', () => {
    const start = updateHeading(null, 1, 0, 16);
    expect(updateHeading(start, 0, 1, 0).heading).toBe(0);
    expect(updateHeading(start, 0, 1, -16).heading).toBe(0);
  });

  it('a tangent along +x (ty = 0) is a direction, not a standstill', () => {
    const up = updateHeading(null, 0, -1, 16);
    const right = updateHeading(up, 1, 0, 16, { smoothing: false });
    expect(right.target).toBe(0);
    expect(right.heading).toBe(0);
  });

  it('straight up or down is not mirrored on the first frame', () => {
    expect(updateHeading(null, 0, 1, 16).mirrored).toBe(false);
    expect(updateHeading(null, 0, -1, 16).mirrored).toBe(false);
  });

  it('with no hysteresis, exactly vertical is never mirrored (both comparisons are strict)', () => {
    const vertical = (previousMirrored: boolean): boolean => {
      const previous: HeadingState = { heading: 0, angle: 0, mirrored: previousMirrored, target: 0 };
      return updateHeading(previous, 0, 1, 16, { smoothing: false, hysteresis: 0 }).mirrored;
    };
    expect(vertical(false)).toBe(false);
    expect(vertical(true)).toBe(false);
  });
});

describe('headingIn', () => {
  it('is the screen heading in the screen convention and its mirror in the math one (y up)', () => {
    expect(headingIn('screen', 90)).toBe(90);
    expect(headingIn('math', 90)).toBe(-90);
    expect(headingIn(undefined, -30)).toBe(30);
  });
});
