import { describe, expect, it } from 'vitest';
import { parameterize, reparameterize, type ArcLength, type ArcMethod } from '../../src/spline/parameterize';
import { bezierSpline } from '../helpers/cubicSpline';
import type { Point } from '../../src/spline/types';

type Piece = readonly [Point, Point, Point, Point];

/** A straight Bézier piece from (x, 0) to (x + 100, 0): constant speed, the fewest Gauss nodes. */
const straight = (x: number): Piece => [
  { x, y: 0 },
  { x: x + 33, y: 0 },
  { x: x + 67, y: 0 },
  { x: x + 100, y: 0 },
];

/** A piece from (x, 0) to (x + 100, 0) with handles crossed far out: a sharp bend, many nodes near it. */
const bent = (x: number): Piece => [
  { x, y: 0 },
  { x: x + 160, y: 90 },
  { x: x - 60, y: 90 },
  { x: x + 100, y: 0 },
];

/** Reads the table everywhere, so that every entry's Gauss rules are chosen (they are chosen on first use). */
function readAll(arc: ArcLength, segments: number): void {
  for (let k = 0; k <= 400; k++) arc.at((k / 400) * arc.length);
  for (let i = 0; i < segments; i++) for (let k = 0; k <= 8; k++) arc.distanceAt(i, k / 8);
}

function expectSame(a: ArcLength, b: ArcLength, segments: number): void {
  expect(a.length).toBe(b.length);
  for (let k = 0; k <= 400; k++) {
    const s = (k / 400) * b.length;
    expect(a.at(s)).toEqual(b.at(s));
  }
  for (let i = 0; i < segments; i++) {
    for (let k = 0; k <= 16; k++) expect(a.distanceAt(i, k / 16)).toBe(b.distanceAt(i, k / 16));
  }
}

describe('reparameterize of a table already read: the changed segments choose their rules anew', () => {
  // A table copied by reparameterize keeps the unchanged segments' rules; the changed segments' rules were
  // chosen for their old shape and must be cleared, or the new shape is integrated with the old node counts.
  const cases: [string, number, number][] = [
    ['the first segment', 0, 0],
    ['one segment inside', 2, 2],
    ['a run of two', 1, 2],
    ['the last two', 3, 4],
  ];
  for (const method of ['gauss', 'simpson'] as ArcMethod[]) {
    for (const [name, first, last] of cases) {
      it(`${method}: ${name} (segments ${first} … ${last}) straight, then bent`, () => {
        const before = bezierSpline([0, 1, 2, 3, 4].map((i) => straight(100 * i)));
        const after = bezierSpline([0, 1, 2, 3, 4].map((i) => (i >= first && i <= last ? bent : straight)(100 * i)));
        const arc = parameterize(before, { method });
        readAll(arc, 5);
        const incremental = reparameterize(arc, after, first, last);
        expectSame(incremental, parameterize(after, { method }), 5);
      });
    }
  }
});
