import { DEFAULT_TENSION } from './bases';
import { ENDS, SPLINE_KINDS, type Ends, type SplineKind, type SplineOptions, type Tcb } from './types';

/** Default Catmull-Rom knot exponent α: 0.5 is centripetal. */
export const DEFAULT_ALPHA = 0.5;

/** Kochanek–Bartels parameters with every value filled in and checked. */
export interface ResolvedTcb {
  readonly tension: number;
  readonly continuity: number;
  readonly bias: number;
}

/** SplineOptions with every default filled in and every value checked. */
export interface ResolvedOptions {
  readonly kind: SplineKind;
  readonly tension: number;
  /** As requested; whether the curve really closes also depends on the point count (n ≥ 3). */
  readonly closed: boolean;
  readonly ends: Ends;
  /** Catmull-Rom α ∈ [0, 1]. */
  readonly alpha: number;
  /** Kochanek–Bartels parameters of points without an override. */
  readonly kb: ResolvedTcb;
  /** Per-point overrides, checked (entries may be undefined or partial). */
  readonly tcb: ReadonlyArray<Tcb | undefined>;
}

const NO_TCB: readonly (Tcb | undefined)[] = Object.freeze([]);

/** Throws a RangeError naming `name` unless v is a number in [min, max]. */
function checkRange(v: unknown, name: string, min: number, max: number): number {
  if (typeof v !== 'number' || !Number.isFinite(v) || v < min || v > max) {
    throw new RangeError(`${name} must be a number in [${min}, ${max}]; got ${String(v)}.`);
  }
  return v;
}

/** Checks the parameters of a Tcb record given under `name` (e.g. "kb" or "tcb[3]"). */
function checkTcb(value: unknown, name: string): void {
  if (typeof value !== 'object' || value === null) {
    throw new TypeError(`${name} must be an object {tension?, continuity?, bias?}; got ${String(value)}.`);
  }
  const t = value as Tcb;
  if (t.tension !== undefined) checkRange(t.tension, `${name}.tension`, -1, 1);
  if (t.continuity !== undefined) checkRange(t.continuity, `${name}.continuity`, -1, 1);
  if (t.bias !== undefined) checkRange(t.bias, `${name}.bias`, -1, 1);
}

/**
 * Fills the defaults (tension 0.5, open, ends 'reflect', α 0.5, T = C = B = 0) and validates the options.
 * @throws TypeError for an unknown kind or ends mode, or a kb / tcb entry that is not an object;
 *   RangeError for a non-finite tension, or an α, TCB tension, continuity or bias out of its range, naming it.
 */
export function resolveOptions(options: SplineOptions): ResolvedOptions {
  const { kind, tension = DEFAULT_TENSION, closed = false, ends = 'reflect', alpha = DEFAULT_ALPHA } = options;
  // Typed callers can pass only listed values, but a JS caller or a document may pass anything.
  if (!(SPLINE_KINDS as readonly unknown[]).includes(kind)) {
    throw new TypeError(`Unknown spline kind ${JSON.stringify(kind)}; use one of ${SPLINE_KINDS.join(', ')}.`);
  }
  if (!(ENDS as readonly unknown[]).includes(ends)) {
    throw new TypeError(`Unknown ends mode ${JSON.stringify(ends)}; use one of ${ENDS.join(', ')}.`);
  }
  if (typeof tension !== 'number' || !Number.isFinite(tension)) {
    throw new RangeError(`Tension must be a finite number; got ${String(tension)}.`);
  }
  checkRange(alpha, 'alpha', 0, 1);
  const kbIn = options.kb ?? {};
  checkTcb(kbIn, 'kb');
  const kb: ResolvedTcb = {
    tension: kbIn.tension ?? 0,
    continuity: kbIn.continuity ?? 0,
    bias: kbIn.bias ?? 0,
  };
  const tcb = options.tcb ?? NO_TCB;
  if (!Array.isArray(tcb)) throw new TypeError('tcb must be an array with one entry per control point.');
  for (let i = 0; i < tcb.length; i++) {
    const entry: unknown = tcb[i];
    if (entry !== undefined) checkTcb(entry, `tcb[${i}]`);
  }
  return { kind, tension, closed, ends, alpha, kb, tcb };
}
