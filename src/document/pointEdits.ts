// The edits of the points themselves: add, move, insert and delete, made by the pointer gestures, the
// keyboard and the Points table (all chunks loaded on first use), apart from the edits the panel makes
// (edits.ts), so that the initial JavaScript carries none of them.
import type { Point } from '../spline/types';
import { checkIndex, type Edit } from './edits';
import { LIMITS, type PathDocument } from './types';

function checkPoint(p: Point): void {
  if (!Number.isFinite(p.x) || !Number.isFinite(p.y)) {
    throw new RangeError(`A point needs finite coordinates; got (${String(p.x)}, ${String(p.y)}).`);
  }
}

function checkRoom(doc: PathDocument): void {
  if (doc.points.length >= LIMITS.points.max) {
    throw new RangeError(`A path holds at most ${LIMITS.points.max} points.`);
  }
}

/** Appends a point (world px) at the end of the path. */
export function addPoint(doc: PathDocument, p: Point): Edit {
  checkPoint(p);
  checkRoom(doc);
  return { doc: { ...doc, points: [...doc.points, { x: p.x, y: p.y }] }, change: { kind: 'points' } };
}

/** Moves point `index` to `p` (world px). Moving a point onto where it is returns the same document. */
export function movePoint(doc: PathDocument, index: number, p: Point): Edit {
  checkIndex(doc, index, 'move');
  checkPoint(p);
  const old = doc.points[index]!;
  if (old.x === p.x && old.y === p.y) return { doc, change: { kind: 'point', index } };
  const points = doc.points.slice();
  // The point keeps its own Kochanek–Bartels overrides where it goes.
  points[index] = old.tcb === undefined ? { x: p.x, y: p.y } : { x: p.x, y: p.y, tcb: old.tcb };
  return { doc: { ...doc, points }, change: { kind: 'point', index } };
}

/**
 * Inserts `p` (world px) so that it becomes point `index`; the points from `index` on move up by one.
 * @param index an integer in [0, points.length]; points.length appends.
 */
export function insertPoint(doc: PathDocument, index: number, p: Point): Edit {
  if (!Number.isInteger(index) || index < 0 || index > doc.points.length) {
    throw new RangeError(`Cannot insert at ${String(index)}: use an index in [0, ${doc.points.length}].`);
  }
  checkPoint(p);
  checkRoom(doc);
  const points = doc.points.slice();
  points.splice(index, 0, { x: p.x, y: p.y });
  return { doc: { ...doc, points }, change: { kind: 'points' } };
}

/** Removes point `index`. */
export function deletePoint(doc: PathDocument, index: number): Edit {
  checkIndex(doc, index, 'delete');
  const points = doc.points.slice();
  points.splice(index, 1);
  return { doc: { ...doc, points }, change: { kind: 'points' } };
}
