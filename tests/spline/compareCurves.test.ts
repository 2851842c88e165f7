import { describe, expect, it } from 'vitest';
import { TENSION_SWEEP, ghostKinds, sampleCurve } from '../../src/spline/compareCurves';
import { createSpline } from '../../src/spline/createSpline';
import { sampleSpline } from '../../src/spline/sampleSpline';
import { SPLINE_KINDS, type Point } from '../../src/spline/types';
import { expectClose } from '../helpers/close';
import { randomWalk } from '../helpers/cubicSpline';

describe('compare curves', () => {
  it('give empty polylines for 0 and 1 points, and a segment for 2', () => {
    for (const kind of SPLINE_KINDS) {
      expect(sampleCurve([], { kind }, 8).length).toBe(0);
      expect(sampleCurve([{ x: 1, y: 2 }], { kind }, 8).length).toBe(0);
    }
    const two: Point[] = [
      { x: 0, y: 0 },
      { x: 100, y: 0 },
    ];
    expect(sampleCurve(two, { kind: 'cardinal' }, 8).length).toBe(2 * 9);
  });

  it('ghost kinds are every kind but the current one, in the list’s order', () => {
    for (const kind of SPLINE_KINDS) {
      const ghosts = ghostKinds(kind);
      expect(ghosts).not.toContain(kind);
      expect([...ghosts, kind].sort()).toEqual([...SPLINE_KINDS].sort());
      expect(ghosts).toEqual(SPLINE_KINDS.filter((k) => ghosts.includes(k)));
    }
  });

  it('sample as the path does: the same numbers as createSpline then sampleSpline, into a reused buffer', () => {
    const points = randomWalk(12, 3);
    const options = { kind: 'b-spline', closed: true } as const;
    const expected = sampleSpline(createSpline(points, options), 16);
    const out = new Float64Array(expected.length + 10);
    const got = sampleCurve(points, options, 16, out);
    expect(Array.from(got)).toEqual(Array.from(expected));
    expect(got.buffer).toBe(out.buffer);
  });

  it('Blended Parabolas lie exactly on Cardinal τ = 0.5 (what the ghost legend says)', () => {
    for (const closed of [false, true]) {
      const points = randomWalk(15, closed ? 8 : 9);
      const blended = sampleCurve(points, { kind: 'blended-parabola', closed }, 32);
      const cardinal = sampleCurve(points, { kind: 'cardinal', tension: 0.5, closed }, 32);
      expect(blended.length).toBe(cardinal.length);
      for (let k = 0; k < blended.length; k++) expectClose(blended[k]!, cardinal[k]!, 1e-12, `sample ${k}`);
      // … and not on any other tension of the sweep.
      const other = sampleCurve(points, { kind: 'cardinal', tension: 1.2, closed }, 32);
      expect(Math.max(...blended.map((v, k) => Math.abs(v - other[k]!)))).toBeGreaterThan(1);
    }
  });

  it('the sweep is the lab’s tensions and τ = 0, in increasing order; τ = 0 is the control polygon', () => {
    expect([...TENSION_SWEEP]).toEqual([0, 0.2, 0.5, 1.2]);
    const points = randomWalk(6, 2);
    const straight = sampleCurve(points, { kind: 'cardinal', tension: 0, ends: 'duplicate' }, 4);
    // Each segment of the τ = 0 curve lies on the chord between its two points.
    for (let s = 0; s < points.length - 1; s++) {
      const a = points[s]!;
      const b = points[s + 1]!;
      for (let j = 0; j <= 4; j++) {
        const x = straight[2 * (4 * s + j)]!;
        const y = straight[2 * (4 * s + j) + 1]!;
        const cross = (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x);
        expectClose(cross / Math.hypot(b.x - a.x, b.y - a.y), 0, 1e-9, `segment ${s} sample ${j}`);
      }
    }
  });
});

describe('compare curves with points the options cannot make a curve of', () => {
  const three: Point[] = [
    { x: 0, y: 0 },
    { x: 50, y: 40 },
    { x: 100, y: 0 },
  ];

  it('give an empty polyline for a non-finite coordinate, a tension out of range or a bad grain', () => {
    const bad: Point[] = [three[0]!, { x: Number.NaN, y: 40 }, three[2]!];
    expect(Array.from(sampleCurve(bad, { kind: 'cardinal' }, 8))).toEqual([]);
    expect(Array.from(sampleCurve(three, { kind: 'cardinal', tension: Number.POSITIVE_INFINITY }, 8))).toEqual([]);
    expect(Array.from(sampleCurve(three, { kind: 'cardinal' }, 0))).toEqual([]);
  });

  it('still throw a TypeError (a missing point is a bug, not a curve to leave out)', () => {
    const holey = [three[0]!, undefined, three[2]!] as unknown as Point[];
    expect(() => sampleCurve(holey, { kind: 'cardinal' }, 8)).toThrow(TypeError);
  });
});
