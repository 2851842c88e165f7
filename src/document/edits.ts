import { checkNumber } from './checkNumber';
import type { Change } from './store';
import { LIMITS, type PathDocument, type Settings } from './types';

/** The result of an edit: the new document and a hint for the store about what changed. */
export interface Edit {
  readonly doc: PathDocument;
  readonly change: Change;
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
