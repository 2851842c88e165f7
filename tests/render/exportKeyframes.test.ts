import { describe, expect, it } from 'vitest';
import { sampleTraversal, type DrivenPath } from '../../src/motion';
import { keyframesCsv, keyframesJson, type KeyframesFile } from '../../src/render/exportKeyframes';
import { createSpline, parameterize } from '../../src/spline';

function pathOf(): DrivenPath {
  const spline = createSpline(
    [
      { x: 0, y: 0 },
      { x: 120, y: 60 },
      { x: 240, y: 0 },
    ],
    { kind: 'cardinal' },
  );
  return { spline, arc: parameterize(spline), version: 1 };
}

describe('keyframesCsv and keyframesJson', () => {
  const samples = sampleTraversal(
    { speed: 100, profile: { kind: 'uniform' }, loop: 'loop', arcLength: true },
    pathOf(),
    24,
  );

  it('writes the header and one CRLF row per frame with the sampled values', () => {
    const rows = keyframesCsv(samples, 'screen').split('\r\n');
    expect(rows[0]).toBe('t,s,x,y,angle,mirrored,speed');
    expect(rows[rows.length - 1]).toBe('');
    expect(rows.length - 2).toBe(samples.t.length);
    const third = rows[3]!.split(',').map(Number);
    expect(third[0]).toBeCloseTo(2 / 24, 6);
    expect(third[1]).toBeCloseTo(samples.s[2]!, 6);
    expect(third[2]).toBeCloseTo(samples.x[2]!, 6);
    expect(third[4]).toBeCloseTo(samples.angle[2]!, 6);
    expect(third[5]).toBe(0);
    expect(third[6]).toBeCloseTo(100, 4);
  });

  it('writes the angle in the convention asked for: the math one mirrors the screen one (y up)', () => {
    const screen = keyframesCsv(samples, 'screen').trim().split('\r\n').slice(1);
    const math = keyframesCsv(samples, 'math').trim().split('\r\n').slice(1);
    // The first half of the arch climbs up the screen: a negative screen angle, a positive math one.
    const climbing = screen.findIndex((row) => Number(row.split(',')[4]) < -10);
    expect(climbing).toBeGreaterThanOrEqual(0);
    math.forEach((row, i) => {
      const m = row.split(',').map(Number);
      const sc = screen[i]!.split(',').map(Number);
      expect(m[4]).toBeCloseTo(-sc[4]!, 6);
      expect([m[0], m[1], m[2], m[3], m[5], m[6]]).toEqual([sc[0], sc[1], sc[2], sc[3], sc[5], sc[6]]);
    });
    expect(Number(math[climbing]!.split(',')[4])).toBeGreaterThan(10);
    const file = JSON.parse(keyframesJson(samples, 'math')) as KeyframesFile;
    expect(file.headingConvention).toBe('math');
    expect(file.frames[climbing]!.angle).toBeCloseTo(-samples.angle[climbing]!, 6);
  });

  it('JSON has the same rows as the CSV', () => {
    const file = JSON.parse(keyframesJson(samples, 'screen')) as KeyframesFile;
    const rows = keyframesCsv(samples, 'screen').trim().split('\r\n').slice(1);
    expect(file.fps).toBe(24);
    expect(file.columns).toEqual(['t', 's', 'x', 'y', 'angle', 'mirrored', 'speed']);
    expect(file.frames.length).toBe(rows.length);
    file.frames.forEach((f, i) => {
      const r = rows[i]!.split(',').map(Number);
      expect([f.t, f.s, f.x, f.y, f.angle, f.mirrored ? 1 : 0, f.speed]).toEqual(r);
    });
  });
});
