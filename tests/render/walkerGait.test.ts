import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  FOREARM,
  GROUND_Y,
  SHIN,
  STRIDE,
  THIGH,
  UPPER_ARM,
  walkerJoints,
  walkerPhase,
} from '../../src/render/walkerGait';
import { walkerStride } from '../../src/render/walker';
import { expectClose } from '../helpers/close';

const phaseArb = fc.double({ min: 0, max: 1, maxExcluded: true, noNaN: true });

describe('walker phase', () => {
  it('is 0 at distance 0, with a non-positive stride or a non-finite distance', () => {
    expect(walkerPhase(-1e-20, 40)).toBe(0);
    expect(walkerPhase(0, 40)).toBe(0);
    expect(walkerPhase(10, 0)).toBe(0);
    expect(walkerPhase(Number.POSITIVE_INFINITY, 40)).toBe(0);
  });

  it('advances one full cycle per stride and wraps to [0, 1)', () => {
    expectClose(walkerPhase(10, 40), 0.25);
    expectClose(walkerPhase(50, 40), 0.25);
    expectClose(walkerPhase(-10, 40), 0.75);
  });

  it('has a stride proportional to the figure height', () => {
    expectClose(walkerStride(100), STRIDE);
    expectClose(walkerStride(50), STRIDE / 2);
  });
});

describe('walker gait', () => {
  it('plants the stance foot: it stays at one place on the ground while the body moves on', () => {
    // Near foot in stance for phase [0, ½): its ground position = distance walked + offset from the hip.
    const planted = walkerJoints(0).footAx;
    for (let p = 0; p < 0.5; p += 0.01) {
      const j = walkerJoints(p);
      expectClose(p * STRIDE + j.footAx, planted, 1e-9, `phase ${p}`);
      expect(j.footAy).toBe(GROUND_Y);
    }
  });

  it('keeps one foot on the ground at every phase (property)', () => {
    fc.assert(
      fc.property(phaseArb, (p) => {
        const j = walkerJoints(p);
        expect(Math.max(j.footAy, j.footBy)).toBe(GROUND_Y);
        expect(j.footAy).toBeLessThanOrEqual(GROUND_Y);
        expect(j.footBy).toBeLessThanOrEqual(GROUND_Y);
      }),
      { seed: 5152, numRuns: 300 },
    );
  });

  it('keeps every bone its length: legs and arms do not stretch (property)', () => {
    fc.assert(
      fc.property(phaseArb, (p) => {
        const j = walkerJoints(p);
        expectClose(Math.hypot(j.kneeAx, j.kneeAy - j.hipY), THIGH, 1e-9);
        expectClose(Math.hypot(j.footAx - j.kneeAx, j.footAy - j.kneeAy), SHIN, 1e-9);
        expectClose(Math.hypot(j.kneeBx, j.kneeBy - j.hipY), THIGH, 1e-9);
        expectClose(Math.hypot(j.footBx - j.kneeBx, j.footBy - j.kneeBy), SHIN, 1e-9);
        expectClose(Math.hypot(j.handAx - j.elbowAx, j.handAy - j.elbowAy), FOREARM, 1e-9);
        expectClose(Math.hypot(j.elbowBx - 2, j.elbowBy - j.shoulderY), UPPER_ARM, 1e-9);
      }),
      { seed: 5153, numRuns: 300 },
    );
  });

  it('bends the knees forwards, never backwards (property)', () => {
    fc.assert(
      fc.property(phaseArb, (p) => {
        const j = walkerJoints(p);
        // The knee lies ahead of (or on) the hip–foot line: hip→foot × hip→knee ≤ 0 with y down.
        const crossA = (j.footAx - 0) * (j.kneeAy - j.hipY) - (j.footAy - j.hipY) * (j.kneeAx - 0);
        expect(crossA).toBeLessThanOrEqual(1e-9);
      }),
      { seed: 5154, numRuns: 300 },
    );
  });

  it('is the same pose with the legs swapped half a cycle later', () => {
    for (const p of [0, 0.1, 0.3, 0.45]) {
      const a = walkerJoints(p);
      const b = walkerJoints(p + 0.5);
      expectClose(b.footBx, a.footAx, 1e-12);
      expectClose(b.kneeBy, a.kneeAy, 1e-12);
      expectClose(b.handBx, a.handAx, 1e-12);
      expectClose(b.hipY, a.hipY, 1e-12);
    }
  });

  it('swings each arm against the leg on its side', () => {
    const j = walkerJoints(0); // near foot forward
    expect(j.footAx).toBeGreaterThan(0);
    expect(j.elbowAx).toBeLessThan(2);
    expect(j.elbowBx).toBeGreaterThan(2);
  });

  it('moves continuously: a small phase step moves every joint a little (property)', () => {
    fc.assert(
      fc.property(phaseArb, (p) => {
        const a = walkerJoints(p);
        const b = walkerJoints(p + 1e-4);
        for (const key of Object.keys(a) as (keyof typeof a)[]) {
          expect(Math.abs(b[key] - a[key])).toBeLessThan(0.05);
        }
      }),
      { seed: 5155, numRuns: 300 },
    );
  });
});
