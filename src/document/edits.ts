import type { Point } from '../spline/types';
import { checkNumber } from './checkNumber';
import type { Change } from './store';
import { LIMITS, type PathDocument, type Settings } from './types';

/** The result of an edit: the new document and a hint for the store about what changed. */
export interface Edit {
  readonly doc: PathDocument;
  readonly change: Change;
}

function checkPoint(p: Point): void {
  if (!Number.isFinite(p.x) || !Number.isFinite(p.y)) {
    throw new RangeError(`A point needs finite coordinates; got (${String(p.x)}, ${String(p.y)}).`);
  }
}

function checkIndex(doc: PathDocument, index: number, what: string): void {
  if (!Number.isInteger(index) || index < 0 || index >= doc.points.length) {
    throw new RangeError(`Cannot ${what} point ${String(index)}: the path has ${doc.points.length} points.`);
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
  points[index] = { x: p.x, y: p.y };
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

/** Removes every point; the settings stay. An empty path returns the same document. */
export function clearPoints(doc: PathDocument): Edit {
  if (doc.points.length === 0) return { doc, change: { kind: 'points' } };
  return { doc: { ...doc, points: [] }, change: { kind: 'points' } };
}

/**
 * Changes one or more settings. Values that equal the current ones change nothing, and when none
 * differs the same document is returned (so the store records no undo step).
 * Numeric settings are checked against LIMITS with checkNumber (a RangeError with its message).
 */
export function setSettings(doc: PathDocument, patch: Partial<Settings>): Edit {
  checkSettings(patch);
  let changed = false;
  for (const key of Object.keys(patch) as (keyof Settings)[]) {
    const value = patch[key];
    if (value === undefined) continue;
    if (!sameValue(doc.settings[key], value)) changed = true;
  }
  if (!changed) return { doc, change: { kind: 'settings' } };
  // A JS caller may pass `{ tension: undefined }`: such keys keep the current value.
  const entries: [string, unknown][] = Object.entries(patch);
  const defined = Object.fromEntries(entries.filter(([, v]) => v !== undefined));
  const settings: Settings = { ...doc.settings, ...defined };
  return { doc: { ...doc, settings }, change: { kind: 'settings' } };
}

function sameValue(a: unknown, b: unknown): boolean {
  if (a === b) return true;
  // Profiles are small records: compare them by their fields.
  if (typeof a === 'object' && typeof b === 'object' && a !== null && b !== null) {
    const ka = Object.keys(a);
    const kb = Object.keys(b);
    return (
      ka.length === kb.length &&
      ka.every((k) => (a as Record<string, unknown>)[k] === (b as Record<string, unknown>)[k])
    );
  }
  return false;
}

/** The numeric settings and their names in messages. */
const NUMERIC_LABELS = { tension: 'Tension', grain: 'Grain', density: 'Density', speed: 'Speed' } as const;

function checkSettings(patch: Partial<Settings>): void {
  for (const key of Object.keys(NUMERIC_LABELS) as (keyof typeof NUMERIC_LABELS)[]) {
    const value = patch[key];
    if (value === undefined) continue;
    const wrong = checkNumber(value, { label: NUMERIC_LABELS[key], ...LIMITS[key] });
    if (wrong !== undefined) throw new RangeError(wrong);
  }
}
