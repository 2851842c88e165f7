import { describe, expect, it } from 'vitest';
import { sampleTraversal, type DrivenPath, type MotionSettings } from '../../src/motion';
import { bezierPathData, curveBox } from '../../src/render/bezierPathData';
import { exportSvgAnimation } from '../../src/render/exportSvgAnimation';
import { createSpline, parameterize } from '../../src/spline';

function pathOf(): DrivenPath {
  const spline = createSpline(
    [
      { x: 100, y: 150 },
      { x: 330, y: 130 },
      { x: 430, y: 250 },
      { x: 300, y: 360 },
      { x: 90, y: 330 },
    ],
    { kind: 'cardinal' },
  );
  return { spline, arc: parameterize(spline), version: 1 };
}

const attr = (svg: string, tag: string, name: string): string =>
  new RegExp(`<${tag}[^>]* ${name}="([^"]*)"`).exec(svg)![1]!;

describe('exportSvgAnimation', () => {
  const path = pathOf();
  const settings: MotionSettings = { speed: 150, profile: { kind: 'ease-in-out' }, loop: 'ping-pong', arcLength: true };
  const samples = sampleTraversal(settings, path, 240);
  const input = {
    pathData: bezierPathData(path.spline),
    samples,
    length: path.arc.length,
    loop: settings.loop,
    box: curveBox(path.spline, 43),
    sprite: { url: 'data:image/png;base64,AAAA', size: 70 },
  };

  it('refuses a traversal without time', () => {
    expect(() => exportSvgAnimation({ ...input, samples: { ...samples, duration: 0 } })).toThrow(RangeError);
  });

  it('rides the exact path with keyPoints and keyTimes that follow the profile there and back', () => {
    const svg = exportSvgAnimation(input);
    expect(svg).not.toMatch(/<script/i);
    expect(attr(svg, 'path', 'd')).toBe(bezierPathData(path.spline));
    const times = attr(svg, 'animateMotion', 'keyTimes').split(';').map(Number);
    const points = attr(svg, 'animateMotion', 'keyPoints').split(';').map(Number);
    expect(points.length).toBe(times.length);
    expect(times[0]).toBe(0);
    expect(times[times.length - 1]).toBe(1);
    for (let i = 1; i < times.length; i++) expect(times[i]!).toBeGreaterThan(times[i - 1]!);
    // Out to the far end in the middle of the traversal and back to the start.
    expect(points[0]).toBe(0);
    expect(Math.max(...points)).toBeCloseTo(1, 3);
    expect(points[points.length - 1]).toBe(0);
    // Every 60 fps frame of the app is within 0.5 px of the keyed distance.
    const frames = sampleTraversal(settings, path, 60);
    for (let k = 0; k < frames.t.length; k++) {
      const u = frames.t[k]! / samples.duration;
      let j = 1;
      while (j < times.length - 1 && times[j]! < u) j++;
      const keyed =
        points[j - 1]! + ((points[j]! - points[j - 1]!) * (u - times[j - 1]!)) / (times[j]! - times[j - 1]!);
      expect(Math.abs(keyed * path.arc.length - frames.s[k]!)).toBeLessThan(0.5);
    }
    expect(attr(svg, 'animateMotion', 'repeatCount')).toBe('indefinite');
    expect(exportSvgAnimation({ ...input, loop: 'once' })).toContain('repeatCount="1" fill="freeze"');
  });

  it('flips the sprite with a discrete scale wherever Pathlab mirrors it', () => {
    const svg = exportSvgAnimation(input);
    const scale = /type="scale"[^>]* calcMode="discrete" values="([^"]*)" keyTimes="([^"]*)"/.exec(svg)!;
    const values = scale[1]!.split(';');
    const keyTimes = scale[2]!.split(';').map(Number);
    expect(values.length).toBe(keyTimes.length);
    expect(values[0]).toBe('1 1');
    expect(values).toContain('1 -1');
    const first = samples.mirrored.indexOf(1);
    expect(keyTimes[values.indexOf('1 -1')]).toBeCloseTo(samples.t[first]! / samples.duration, 5);
  });
});
