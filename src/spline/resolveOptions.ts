import { DEFAULT_TENSION } from './bases';
import type { Ends, SplineKind, SplineOptions } from './types';

/** SplineOptions with every default filled in and every value checked. */
export interface ResolvedOptions {
  readonly kind: SplineKind;
  readonly tension: number;
  /** As requested; whether the curve really closes also depends on the point count (n ≥ 3). */
  readonly closed: boolean;
  readonly ends: Ends;
}

const KINDS: readonly SplineKind[] = ['cardinal', 'blended-parabola', 'b-spline', 'bezier'];
const ENDS: readonly Ends[] = ['reflect', 'duplicate', 'none'];

/**
 * Fills the defaults (tension 0.5, open, ends 'reflect') and validates the options.
 * @throws TypeError for an unknown kind or ends mode; RangeError for a non-finite tension.
 */
export function resolveOptions(options: SplineOptions): ResolvedOptions {
  const { kind, tension = DEFAULT_TENSION, closed = false, ends = 'reflect' } = options;
  if (!KINDS.includes(kind)) {
    throw new TypeError(`Unknown spline kind ${JSON.stringify(kind)}; use one of ${KINDS.join(', ')}.`);
  }
  if (!ENDS.includes(ends)) {
    throw new TypeError(`Unknown ends mode ${JSON.stringify(ends)}; use one of ${ENDS.join(', ')}.`);
  }
  if (typeof tension !== 'number' || !Number.isFinite(tension)) {
    throw new RangeError(`Tension must be a finite number; got ${String(tension)}.`);
  }
  return { kind, tension, closed: closed, ends };
}

/** Whether a curve over `pointCount` points really closes: closed was asked for and n ≥ 3. */
export function isClosed(pointCount: number, options: ResolvedOptions): boolean {
  return options.closed && pointCount >= 3;
}
