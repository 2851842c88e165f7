import { describe, expect, it } from 'vitest';
import { OCCLUDER_CELL, createOccluder, occluded } from '../../src/render/occluder';
import { settle } from '../../src/render/snappedDots';

/** An occluder for a 40 × 24 px canvas (5 × 3 blocks) with the blocks `opaque` ([column, row]) set. */
function occluderWith(opaque: [number, number][]) {
  const o = createOccluder(5 * OCCLUDER_CELL, 3 * OCCLUDER_CELL);
  for (const [c, r] of opaque) o.cells[r * o.stride + c] = 1;
  settle(o);
  return o;
}

describe('occluder', () => {
  it('has a block per OCCLUDER_CELL px, rounded up, and starts with nothing opaque', () => {
    const o = createOccluder(41, 17);
    expect(o.stride).toBe(6);
    expect(o.cells.length).toBe(6 * 3);
    expect(o.cells.every((c) => c === 0)).toBe(true);
  });

  it('calls a box hidden only when every block it touches is opaque', () => {
    const o = occluderWith([
      [1, 1],
      [2, 1],
    ]);
    const C = OCCLUDER_CELL;
    expect(occluded(o, C, C, 3 * C, 2 * C)).toBe(true);
    expect(occluded(o, C + 1, C + 1, 2 * C + 3, 2 * C - 1)).toBe(true);
    // One pixel into a clear block, on each side.
    expect(occluded(o, C - 1, C, 3 * C, 2 * C)).toBe(false);
    expect(occluded(o, C, C, 3 * C + 1, 2 * C)).toBe(false);
    expect(occluded(o, C, C - 0.5, 3 * C, 2 * C)).toBe(false);
    expect(occluded(o, C, C, 3 * C, 2 * C + 0.5)).toBe(false);
    // Wholly off the canvas: nothing there is known to be covered.
    expect(occluded(o, -20, -20, -1, -1)).toBe(false);
  });

  it('marks as inner the blocks whose eight neighbours are opaque too, never one on the edge', () => {
    const all: [number, number][] = [];
    for (let r = 0; r < 3; r++) for (let c = 0; c < 5; c++) all.push([c, r]);
    const full = occluderWith(all);
    expect([...full.inner]).toEqual([0, 0, 0, 0, 0, 0, 1, 1, 1, 0, 0, 0, 0, 0, 0]);
    // A clear corner block spoils the inner block next to it only.
    const corner = occluderWith(all.filter(([c, r]) => !(c === 0 && r === 0)));
    expect([...corner.inner]).toEqual([0, 0, 0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 0, 0]);
    const edge = occluderWith(all.filter(([c, r]) => !(c === 2 && r === 2)));
    expect([...edge.inner]).toEqual([0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]);
  });
});
