import { describe, expect, it } from 'vitest';
import { LOOP_MODES, sampleTraversal, type DrivenPath, type MotionSettings } from '../../src/motion';
import { bezierPathData, curveBox } from '../../src/render/bezierPathData';
import { exportCssAnimation } from '../../src/render/exportCssAnimation';
import { createSpline, parameterize, type Point } from '../../src/spline';

const U_TURN: Point[] = [
  { x: 100, y: 150 },
  { x: 330, y: 130 },
  { x: 430, y: 250 },
  { x: 300, y: 360 },
  { x: 90, y: 330 },
];

function pathOf(points: readonly Point[]): DrivenPath {
  const spline = createSpline(points, { kind: 'cardinal' });
  return { spline, arc: parameterize(spline), version: 1 };
}

/** The keyframes of one @keyframes rule: [percent, value] pairs. */
function keyframes(css: string, name: string, property: string): [number, string][] {
  const body = new RegExp(`@keyframes ${name} \\{([^@]*?)\\n\\}`).exec(css)![1]!;
  const re = new RegExp(`([\\d.]+)% \\{ ${property}: ([^;]+); \\}`, 'g');
  return [...body.matchAll(re)].map((m) => [Number(m[1]), m[2]!]);
}

/** Linear interpolation of [percent, px] keyframes at `percent`. */
function at(keys: [number, number][], percent: number): number {
  let j = 1;
  while (j < keys.length - 1 && keys[j]![0] < percent) j++;
  const [p0, v0] = keys[j - 1]!;
  const [p1, v1] = keys[j]!;
  return p1 > p0 ? v0 + ((v1 - v0) * (percent - p0)) / (p1 - p0) : v1;
}

const SPRITE = { url: 'data:image/png;base64,AAAA', size: 70 };

describe('exportCssAnimation', () => {
  const path = pathOf(U_TURN);
  const L = path.arc.length;

  it('refuses a traversal without time', () => {
    const samples = {
      ...sampleTraversal({ speed: 100, profile: { kind: 'uniform' }, loop: 'loop', arcLength: true }, path, 30),
      duration: 0,
    };
    expect(() =>
      exportCssAnimation({
        pathData: '',
        samples,
        length: L,
        loop: 'loop',
        box: curveBox(path.spline, 0),
        sprite: SPRITE,
      }),
    ).toThrow(RangeError);
  });

  it('is a page with no script, the exact path data, and distance keyframes within 0.5 px at every frame', () => {
    for (const loop of LOOP_MODES) {
      const settings: MotionSettings = { speed: 180, profile: { kind: 'ease-in-out' }, loop, arcLength: true };
      const fine = sampleTraversal(settings, path, 240);
      const css = exportCssAnimation({
        pathData: bezierPathData(path.spline),
        samples: fine,
        length: L,
        loop,
        box: curveBox(path.spline, 43),
        sprite: SPRITE,
      });
      expect(css.html).not.toMatch(/<script/i);
      expect(css.css).toContain(`offset-path: path("${bezierPathData(path.spline)}")`);
      expect(css.css).toContain(loop === 'once' ? 'linear 1 both' : 'linear infinite both');
      const distance = keyframes(css.css, 'pathlab-distance', 'offset-distance').map(
        ([p, v]) => [p, parseFloat(v)] as [number, number],
      );
      expect(distance[0]![0]).toBe(0);
      expect(distance[distance.length - 1]![0]).toBe(100);
      // Far fewer keyframes than samples, yet every frame of the app at 60 fps is within 0.5 px.
      expect(distance.length).toBeLessThan(fine.t.length / 4);
      const frames = sampleTraversal(settings, path, 60);
      for (let k = 0; k < frames.t.length; k++) {
        if (frames.t[k]! > fine.duration) continue;
        const page = at(distance, (100 * frames.t[k]!) / fine.duration);
        expect(Math.abs(page - frames.s[k]!)).toBeLessThan(0.5);
      }
      // The closing keyframe: the end of the path, or its start again after ping-pong's way back.
      expect(distance[distance.length - 1]![1]).toBeCloseTo(loop === 'ping-pong' ? 0 : L, 5);
    }
  });

  it('keys the heading without jumps and flips the sprite where Pathlab mirrors it', () => {
    const settings: MotionSettings = { speed: 180, profile: { kind: 'uniform' }, loop: 'once', arcLength: true };
    const fine = sampleTraversal(settings, path, 240);
    const css = exportCssAnimation({
      pathData: bezierPathData(path.spline),
      samples: fine,
      length: L,
      loop: 'once',
      box: curveBox(path.spline, 43),
      sprite: SPRITE,
    });
    const rotate = keyframes(css.css, 'pathlab-heading', 'offset-rotate').map(([, v]) => parseFloat(v));
    for (let i = 1; i < rotate.length; i++) expect(Math.abs(rotate[i]! - rotate[i - 1]!)).toBeLessThan(90);
    // The U-turn: heading right at the start, left (≈ ±180°) at the end, turning clockwise on screen.
    expect(Math.abs(rotate[0]!)).toBeLessThan(20);
    expect(rotate[rotate.length - 1]!).toBeGreaterThan(150);
    const mirror = keyframes(css.css, 'pathlab-mirror', 'transform');
    expect(mirror[0]![1]).toBe('none');
    expect(mirror[mirror.length - 1]![1]).toBe('scaleY(-1)');
    const flip = mirror.find(([, v]) => v === 'scaleY(-1)')![0];
    const k = fine.mirrored.indexOf(1);
    expect(flip).toBeCloseTo((100 * fine.t[k]!) / fine.duration, 3);
  });
});
