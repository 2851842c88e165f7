import fc from 'fast-check';
import type { Ends, SplineKind, SplineOptions } from '../../src/spline';
import { ENDS as ALL_ENDS, SPLINE_KINDS } from '../../src/spline/types';

export const KINDS: readonly SplineKind[] = SPLINE_KINDS;
export const ENDS: readonly Ends[] = ALL_ENDS;

/** Random spline options of every kind, end mode and closed flag, with the given tension values. */
export function splineOptions(
  tension: fc.Arbitrary<number> = fc.double({ min: -1, max: 2, noNaN: true }),
): fc.Arbitrary<SplineOptions> {
  return fc.record({
    kind: fc.constantFrom(...KINDS),
    tension,
    closed: fc.boolean(),
    ends: fc.constantFrom(...ENDS),
  });
}
