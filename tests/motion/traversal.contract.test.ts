import { describe, expect, it } from 'vitest';
import {
  createTraversal,
  sampleTraversal,
  traversalDuration,
  traversalFrameCount,
  type DrivenPath,
  type MotionSettings,
} from '../../src/motion';
import { createSpline, parameterize, type Point } from '../../src/spline';
import { expectClose } from '../helpers/close';

function pathOf(points: readonly Point[]): DrivenPath {
  const spline = createSpline(points, { kind: 'cardinal' });
  return { spline, arc: parameterize(spline), version: 1 };
}

/** 100 px along x: a straight line (reflect phantoms), so uniform motion covers it at exactly the speed. */
const LINE = pathOf([
  { x: 0, y: 0 },
  { x: 100, y: 0 },
]);
const ONCE: MotionSettings = { speed: 100, profile: { kind: 'uniform' }, loop: 'once', arcLength: true };

describe('traversal: its messages', () => {
  it('a frame rate that is not > 0 is named', () => {
    expect(() => traversalFrameCount(ONCE, 1, -24)).toThrow(
      new RangeError('The frame rate must be a number > 0 frames per second, got -24.'),
    );
    expect(() => createTraversal(ONCE, LINE, 0)).toThrow(
      new RangeError('The frame rate must be a number > 0 frames per second, got 0.'),
    );
  });

  it('a path without segments, or with segments but no length, has nothing to export', () => {
    const message = new RangeError('There is no path to export: draw at least two points first.');
    expect(() => createTraversal(ONCE, pathOf([]), 24)).toThrow(message);
    const still = pathOf([
      { x: 5, y: 5 },
      { x: 5, y: 5 },
    ]);
    expect(still.spline.segmentCount).toBe(1);
    expect(() => createTraversal(ONCE, still, 24)).toThrow(message);
  });

  it('a frame out of order names the one expected and the one asked for', () => {
    const tr = createTraversal(ONCE, LINE, 10);
    expect(() => tr.frame(1)).toThrow(new RangeError('Frames are stepped in order: expected frame 0, got 1.'));
    tr.frame(0);
    tr.frame(1);
    expect(() => tr.frame(1)).toThrow(new RangeError('Frames are stepped in order: expected frame 2, got 1.'));
  });
});

describe('traversal: its duration', () => {
  it('is 0 for a length that is not a positive number', () => {
    for (const length of [0, -10, Number.NaN]) expect(traversalDuration(ONCE, length)).toBe(0);
  });
});

describe('traversal: a once run', () => {
  it('has its speed at the instant of arrival and 0 on frames after it', () => {
    // 1 s over 100 px at 10 fps: frames at 0 … 1 s; the arrival at exactly 1 s still moves at 100 px/s.
    const k = sampleTraversal(ONCE, LINE, 10);
    expect(k.t.length).toBe(11);
    expectClose(k.duration, 1);
    expectClose(k.speed[10]!, 100, 1e-6);
    expectClose(k.s[10]!, 100, 1e-9);
    // 1.05 s: the 11th frame at 1.1 s is past the arrival and stands still.
    const late = sampleTraversal({ ...ONCE, speed: 100 / 1.05 }, LINE, 10);
    expect(late.t.length).toBe(12);
    expect(late.speed[11]).toBe(0);
    expectClose(late.speed[10]!, 100 / 1.05, 1e-6);
  });

  it('rows carry the frame time, position, panel heading and mirror', () => {
    const left = pathOf([
      { x: 100, y: 0 },
      { x: 0, y: 0 },
    ]);
    const k = sampleTraversal(ONCE, left, 10);
    expect(k.t.length).toBe(11);
    for (let i = 0; i < 11; i++) {
      expectClose(k.t[i]!, i / 10);
      expectClose(k.x[i]!, 100 - 10 * i, 1e-9);
      expectClose(k.y[i]!, 0, 1e-9);
      expect(k.mirrored[i]).toBe(1);
      expectClose(Math.abs(k.angle[i]!), 180, 1e-9);
    }
    expect(k.target).toBe(100);
    expect(k.fps).toBe(10);
    const right = sampleTraversal(ONCE, LINE, 10);
    expect(Array.from(right.mirrored)).toEqual(new Array<number>(11).fill(0));
    expect(Array.from(right.angle)).toEqual(new Array<number>(11).fill(0));
  });
});
