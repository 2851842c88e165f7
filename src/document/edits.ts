import { checkNumber } from './checkNumber';
import type { Change } from './store';
import { LIMITS, type PathDocument, type PointTcb, type Settings } from './types';

/** The result of an edit: the new document and a hint for the store about what changed. */
export interface Edit {
  readonly doc: PathDocument;
  readonly change: Change;
}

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
const NUMERIC_LABELS = {
  tension: 'Tension',
  grain: 'Grain',
  density: 'Density',
  speed: 'Speed',
  alpha: 'Alpha',
  kbTension: 'TCB tension',
  kbContinuity: 'Continuity',
  kbBias: 'Bias',
} as const;

function checkSettings(patch: Partial<Settings>): void {
  for (const key of Object.keys(NUMERIC_LABELS) as (keyof typeof NUMERIC_LABELS)[]) {
    const value = patch[key];
    if (value === undefined) continue;
    const wrong = checkNumber(value, { label: NUMERIC_LABELS[key], ...LIMITS[key] });
    if (wrong !== undefined) throw new RangeError(wrong);
  }
}
