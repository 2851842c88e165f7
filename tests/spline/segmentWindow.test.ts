import { describe, expect, it } from 'vitest';
import { segmentWindow, type WindowOptions } from '../../src/spline/segmentWindow';
import type { Point } from '../../src/spline/types';

/** Seven points with distinct coordinates, so that a wrong index shows in x and y as well. */
const P: Point[] = Array.from({ length: 7 }, (_, i) => ({ x: 10 * i + 1, y: i * i - 3 }));
const open = (ends: WindowOptions['ends']): WindowOptions => ({ kind: 'cardinal', closed: false, ends });
const closed: WindowOptions = { kind: 'b-spline', closed: true, ends: 'reflect' };
/** The window as [role, index, x, y] rows. */
const rows = (w: ReturnType<typeof segmentWindow>) => w?.map((p) => [p.role, p.index, p.x, p.y]) ?? null;
const pt = (i: number) => ['point', i, P[i]!.x, P[i]!.y];

describe('segmentWindow: degenerate inputs', () => {
  it('no window for a segment index that is negative, fractional or not a number', () => {
    for (const segment of [-1, 0.5, Number.NaN, Infinity]) {
      expect(segmentWindow(P, open('reflect'), segment)).toBeNull();
      expect(segmentWindow(P, closed, segment)).toBeNull();
      expect(segmentWindow(P, { kind: 'bezier', closed: false, ends: 'reflect' }, segment)).toBeNull();
    }
  });

  it('no window with fewer than two points; two points make one segment between two phantoms', () => {
    expect(segmentWindow([], open('reflect'), 0)).toBeNull();
    expect(segmentWindow(P.slice(0, 1), open('reflect'), 0)).toBeNull();
    const two = P.slice(0, 2);
    expect(rows(segmentWindow(two, open('reflect'), 0))).toEqual([
      ['phantom', 0, 2 * P[0]!.x - P[1]!.x, 2 * P[0]!.y - P[1]!.y],
      pt(0),
      pt(1),
      ['phantom', 1, 2 * P[1]!.x - P[0]!.x, 2 * P[1]!.y - P[0]!.y],
    ]);
    expect(segmentWindow(two, open('reflect'), 1)).toBeNull();
    // Two points cannot close: the open rule applies.
    expect(rows(segmentWindow(two, { ...closed, ends: 'duplicate' }, 0))).toEqual([
      ['phantom', 0, P[0]!.x, P[0]!.y],
      pt(0),
      pt(1),
      ['phantom', 1, P[1]!.x, P[1]!.y],
    ]);
  });
});

describe('segmentWindow: the windows of the fixed-matrix kinds', () => {
  it('open with phantoms: segment i reads E_i … E_{i+3}, the last one the phantom past Pₙ₋₁', () => {
    expect(rows(segmentWindow(P, open('reflect'), 2))).toEqual([pt(1), pt(2), pt(3), pt(4)]);
    expect(rows(segmentWindow(P, open('reflect'), 5))).toEqual([
      pt(4),
      pt(5),
      pt(6),
      ['phantom', 6, 2 * P[6]!.x - P[5]!.x, 2 * P[6]!.y - P[5]!.y],
    ]);
    expect(rows(segmentWindow(P, open('duplicate'), 5))![3]).toEqual(['phantom', 6, P[6]!.x, P[6]!.y]);
    expect(segmentWindow(P, open('reflect'), 6)).toBeNull();
  });

  it("open with ends 'none': segment i reads P_i … P_{i+3}, n − 3 segments", () => {
    expect(rows(segmentWindow(P, open('none'), 0))).toEqual([pt(0), pt(1), pt(2), pt(3)]);
    expect(rows(segmentWindow(P, open('none'), 3))).toEqual([pt(3), pt(4), pt(5), pt(6)]);
    expect(segmentWindow(P, open('none'), 4)).toBeNull();
  });

  it('closed: segment i reads Pᵢ₋₁ … Pᵢ₊₂ mod n, n segments, whatever the ends mode', () => {
    expect(rows(segmentWindow(P, closed, 0))).toEqual([pt(6), pt(0), pt(1), pt(2)]);
    expect(rows(segmentWindow(P, closed, 3))).toEqual([pt(2), pt(3), pt(4), pt(5)]);
    expect(rows(segmentWindow(P, { ...closed, ends: 'none' }, 5))).toEqual([pt(4), pt(5), pt(6), pt(0)]);
    expect(rows(segmentWindow(P, closed, 6))).toEqual([pt(5), pt(6), pt(0), pt(1)]);
    expect(segmentWindow(P, closed, 7)).toBeNull();
    const three = P.slice(0, 3);
    expect(rows(segmentWindow(three, closed, 2))).toEqual([pt(1), pt(2), pt(0), pt(1)]);
  });
});

describe('segmentWindow: Bézier pieces', () => {
  const anchorHandles = (indices: number[]) =>
    indices.map((i, j) => [j === 0 || j === 3 ? 'anchor' : 'handle', i, P[i]!.x, P[i]!.y]);

  it('open: piece k is P₃ₖ … P₃ₖ₊₃; a leftover of one or two points has none', () => {
    expect(rows(segmentWindow(P, { kind: 'bezier', closed: false, ends: 'none' }, 0))).toEqual(
      anchorHandles([0, 1, 2, 3]),
    );
    expect(rows(segmentWindow(P, { kind: 'bezier', closed: false, ends: 'reflect' }, 1))).toEqual(
      anchorHandles([3, 4, 5, 6]),
    );
    expect(segmentWindow(P, { kind: 'bezier', closed: false, ends: 'reflect' }, 2)).toBeNull();
    expect(segmentWindow(P.slice(0, 6), { kind: 'bezier', closed: false, ends: 'reflect' }, 1)).toBeNull();
  });

  it('closed: the last piece ends at P₀', () => {
    const six = P.slice(0, 6);
    const bez: WindowOptions = { kind: 'bezier', closed: true, ends: 'reflect' };
    expect(rows(segmentWindow(six, bez, 1))).toEqual(anchorHandles([3, 4, 5, 0]));
    expect(segmentWindow(six, bez, 2)).toBeNull();
    // Seven points closed: the pieces are P₀…P₃ and P₃…P₆; P₆ → P₀ is a leftover with no full window.
    expect(rows(segmentWindow(P, bez, 1))).toEqual(anchorHandles([3, 4, 5, 6]));
    expect(segmentWindow(P, bez, 2)).toBeNull();
  });
});
