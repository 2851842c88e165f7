// The edits of the points themselves: add, move, insert and delete, made by the pointer gestures, the
// keyboard and the Points table, and a point's Kochanek–Bartels overrides, made by the "Selected point"
// group (all loaded after the first frame or on first use), apart from the edits the panel makes (edits.ts),
// so that the initial JavaScript carries none of them.
import type { Point } from '../spline/types';
import { checkNumber } from './checkNumber';
import type { Edit } from './edits';
import { LIMITS, type PathDocument, type PointTcb } from './types';

/** Throws a RangeError, saying what could not be done, unless `index` names a point of `doc`. */
export function checkIndex(doc: PathDocument, index: number, what: string): void {
  if (!Number.isInteger(index) || index < 0 || index >= doc.points.length) {
    throw new RangeError(`Cannot ${what} point ${String(index)}: the path has ${doc.points.length} points.`);
  }
}

/** A change to a point's Kochanek–Bartels overrides: a number sets one, null clears it, undefined keeps it. */
export type PointTcbPatch = { readonly [K in keyof PointTcb]?: number | null };

const TCB_LABELS = { tension: 'Point tension', continuity: 'Point continuity', bias: 'Point bias' } as const;

/**
 * Sets or clears Kochanek–Bartels overrides of point `index` (each ∈ [−1, 1]; null clears one, and a point
 * left with none has no `tcb`). Nothing changing returns the same document (no undo step).
 * @throws RangeError for a bad index or a value out of range, naming the field.
 */
export function setPointTcb(doc: PathDocument, index: number, patch: PointTcbPatch): Edit {
  checkIndex(doc, index, 'change');
  const old = doc.points[index]!;
  const next: { tension?: number; continuity?: number; bias?: number } = {};
  for (const key of Object.keys(TCB_LABELS) as (keyof PointTcb)[]) {
    const value = patch[key];
    if (value === null) continue; // cleared
    if (value === undefined) {
      const kept = old.tcb?.[key];
      if (kept !== undefined) next[key] = kept;
      continue;
    }
    const wrong = checkNumber(value, { label: TCB_LABELS[key], ...LIMITS.pointTcb });
    if (wrong !== undefined) throw new RangeError(wrong);
    next[key] = value + 0;
  }
  const same = (['tension', 'continuity', 'bias'] as const).every((k) => old.tcb?.[k] === next[k]);
  if (same) return { doc, change: { kind: 'point', index } };
  const points = doc.points.slice();
  points[index] = Object.keys(next).length === 0 ? { x: old.x, y: old.y } : { x: old.x, y: old.y, tcb: next };
  return { doc: { ...doc, points }, change: { kind: 'point', index } };
}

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
