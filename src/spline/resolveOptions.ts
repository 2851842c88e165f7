import { DEFAULT_TENSION } from './bases';
import { ENDS, SPLINE_KINDS, type Ends, type SplineKind, type SplineOptions } from './types';

/** SplineOptions with every default filled in and every value checked. */
export interface ResolvedOptions {
  readonly kind: SplineKind;
  readonly tension: number;
  /** As requested; whether the curve really closes also depends on the point count (n ≥ 3). */
  readonly closed: boolean;
  readonly ends: Ends;
}

/**
 * Fills the defaults (tension 0.5, open, ends 'reflect') and validates the options.
 * @throws TypeError for an unknown kind or ends mode; RangeError for a non-finite tension.
 */
export function resolveOptions(options: SplineOptions): ResolvedOptions {
  const { kind, tension = DEFAULT_TENSION, closed = false, ends = 'reflect' } = options;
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
  return { kind, tension, closed, ends };
}
