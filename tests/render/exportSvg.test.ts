import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { DEFAULT_SETTINGS, EMPTY_DOCUMENT, type PathDocument, type Settings } from '../../src/document/types';
import { escapeXml, exportSvg, formatNumber } from '../../src/render/exportSvg';
import { createSpline } from '../../src/spline';
import type { Point, SplineKind } from '../../src/spline/types';
import { expectClose } from '../helpers/close';
import { ENDS, SPLINE_KINDS } from '../../src/spline/types';

const KINDS: readonly SplineKind[] = SPLINE_KINDS;

/** A generous ceiling for the heavy tests, not a speed claim: the machine is shared. */
const SLOW_TEST_TIMEOUT_MS = 120_000;

const docOf = (points: Point[], settings: Partial<Settings> = {}): PathDocument => ({
  points,
  settings: { ...DEFAULT_SETTINGS, ...settings },
});

interface Cubic {
  p: number[]; // 8 numbers: x0 y0 x1 y1 x2 y2 x3 y3
}

/** The path's cubic segments, read back from `d` (M sets the pen, each C is one segment). */
function cubicsOf(svg: string): Cubic[] {
  const m = /<path d="([^"]*)"/.exec(svg);
  if (!m) return [];
  const out: Cubic[] = [];
  let pen: [number, number] = [NaN, NaN];
  for (const cmd of m[1]!.match(/[MC][^MC]*/g) ?? []) {
    const nums = cmd
      .slice(1)
      .trim()
      .split(/[\s,]+/)
      .map(Number);
    for (const n of nums) expect(Number.isFinite(n)).toBe(true);
    if (cmd[0] === 'M') {
      expect(nums).toHaveLength(2);
      pen = [nums[0]!, nums[1]!];
    } else {
      expect(nums).toHaveLength(6);
      out.push({ p: [pen[0], pen[1], ...nums] });
      pen = [nums[4]!, nums[5]!];
    }
  }
  return out;
}

function bezierAt(c: Cubic, u: number): Point {
  const v = 1 - u;
  const w = [v * v * v, 3 * v * v * u, 3 * v * u * u, u * u * u];
  let x = 0;
  let y = 0;
  for (let k = 0; k < 4; k++) {
    x += w[k]! * c.p[2 * k]!;
    y += w[k]! * c.p[2 * k + 1]!;
  }
  return { x, y };
}

function viewBoxOf(svg: string): number[] {
  const m = /viewBox="([^"]+)"/.exec(svg);
  return m![1]!.split(' ').map(Number);
}

/** Checks that the C commands reproduce the spline at u = 0, 1/3, 2/3, 1 of every segment. */
function expectReproduces(doc: PathDocument, tol = 1e-6): void {
  const svg = exportSvg(doc);
  const { kind, tension, closed, ends } = doc.settings;
  const spline = createSpline(doc.points, { kind, tension, closed, ends });
  const cubics = cubicsOf(svg);
  expect(cubics).toHaveLength(spline.segmentCount);
  const [vx, vy, vw, vh] = viewBoxOf(svg);
  cubics.forEach((c, s) => {
    for (const u of [0, 1 / 3, 2 / 3, 1]) {
      const want = spline.point(s, u);
      const got = bezierAt(c, u);
      expectClose(got.x, want.x, tol, `segment ${s} x at u=${u}`);
      expectClose(got.y, want.y, tol, `segment ${s} y at u=${u}`);
      expect(want.x).toBeGreaterThanOrEqual(vx!);
      expect(want.x).toBeLessThanOrEqual(vx! + vw!);
      expect(want.y).toBeGreaterThanOrEqual(vy!);
      expect(want.y).toBeLessThanOrEqual(vy! + vh!);
    }
  });
}

describe('formatNumber', () => {
  it('writes the shortest form, rounded to 1e-6, never -0', () => {
    expect(formatNumber(0)).toBe('0');
    expect(formatNumber(-0)).toBe('0');
    expect(formatNumber(-1e-9)).toBe('0');
    expect(formatNumber(12.5)).toBe('12.5');
    expect(formatNumber(0.1 + 0.2)).toBe('0.3');
    expect(formatNumber(1 / 3)).toBe('0.333333');
    expect(formatNumber(-123456.7890123)).toBe('-123456.789012');
    expect(formatNumber(1e9)).toBe('1000000000');
  });

  it('refuses non-finite numbers instead of writing NaN', () => {
    expect(() => formatNumber(NaN)).toThrow(RangeError);
    expect(() => formatNumber(Infinity)).toThrow(RangeError);
  });
});

describe('escapeXml', () => {
  it('escapes the five XML specials', () => {
    expect(escapeXml(`<a href="x">'&'</a>`)).toBe('&#60;a href=&#34;x&#34;&#62;&#39;&#38;&#39;&#60;/a&#62;');
  });
});

describe('exportSvg', () => {
  it('writes an empty, valid picture for an empty document', () => {
    const svg = exportSvg(EMPTY_DOCUMENT);
    expect(svg).toMatch(/^<\?xml version="1.0" encoding="UTF-8"\?>\n<svg xmlns="http:\/\/www.w3.org\/2000\/svg"/);
    expect(svg).not.toMatch(/<path|<circle|<polyline/);
    expect(viewBoxOf(svg)).toEqual([-24, -24, 48, 48]);
    expect(svg).not.toMatch(/NaN|Infinity/);
  });

  it('draws one point as a circle and no curve', () => {
    const svg = exportSvg(docOf([{ x: 10, y: 20 }]));
    expect(svg).toContain('<circle cx="10" cy="20" r="5"/>');
    expect(svg).not.toMatch(/<path|<polyline/);
    expect(viewBoxOf(svg)).toEqual([-14, -4, 48, 48]);
  });

  it('draws the control polygon, open and closed', () => {
    const pts = [
      { x: 0, y: 0 },
      { x: 100, y: 0 },
      { x: 100, y: 50 },
    ];
    expect(exportSvg(docOf(pts))).toContain('<polyline points="0,0 100,0 100,50"/>');
    expect(exportSvg(docOf(pts, { closed: true }))).toContain('<polygon points="0,0 100,0 100,50"/>');
  });

  it('escapes the title', () => {
    expect(exportSvg(EMPTY_DOCUMENT, { title: '<script>alert("x")</script>' })).toContain(
      '<title>&#60;script&#62;alert(&#34;x&#34;)&#60;/script&#62;</title>',
    );
  });

  it('starts with M and has one C per segment for every kind, two to seven points', () => {
    for (const kind of KINDS) {
      for (let n = 2; n <= 7; n++) {
        const pts = Array.from({ length: n }, (_, i) => ({ x: 40 * i, y: (i % 2) * 60 }));
        const svg = exportSvg(docOf(pts, { kind }));
        const d = /<path d="([^"]*)"/.exec(svg)?.[1] ?? '';
        const segs = createSpline(pts, { kind }).segmentCount;
        expect((d.match(/C/g) ?? []).length, `${kind} n=${n}`).toBe(segs);
        if (segs) expect(d).toMatch(/^M[^MC]+C/);
        expect((d.match(/M/g) ?? []).length, `${kind} n=${n} is one subpath`).toBe(segs ? 1 : 0);
        expectReproduces(docOf(pts, { kind }));
      }
    }
  });

  it(
    'reproduces every kind exactly, open and closed, every end rule and tension',
    () => {
      const pts = [
        { x: 12.25, y: 300 },
        { x: 140, y: 80.5 },
        { x: 260, y: 310 },
        { x: 400.75, y: 60 },
        { x: 520, y: 280 },
        { x: 610, y: 120.125 },
      ];
      for (const kind of KINDS) {
        for (const closed of [false, true]) {
          for (const ends of ENDS) {
            for (const tension of [0, 0.5, 1.35, 2]) expectReproduces(docOf(pts, { kind, closed, ends, tension }));
          }
        }
      }
    },
    SLOW_TEST_TIMEOUT_MS,
  );

  it(
    'reproduces random paths for every kind (seeded, 300 runs)',
    () => {
      const coord = fc.double({ min: -5000, max: 5000, noNaN: true });
      fc.assert(
        fc.property(
          fc.array(fc.record({ x: coord, y: coord }), { minLength: 0, maxLength: 12 }),
          fc.constantFrom(...KINDS),
          fc.boolean(),
          fc.constantFrom(...ENDS),
          fc.double({ min: 0, max: 2, noNaN: true }),
          (points, kind, closed, ends, tension) => {
            // Control points are rounded to 1e-6 px, and the Bézier weights sum to 1.
            expectReproduces(docOf(points, { kind, closed, ends, tension }), 1e-6);
          },
        ),
        { seed: 20_261_213, numRuns: 300 },
      );
    },
    SLOW_TEST_TIMEOUT_MS,
  );
});
