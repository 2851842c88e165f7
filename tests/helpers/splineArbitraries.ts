import fc from 'fast-check';
import type { Ends, SplineKind, SplineOptions } from '../../src/spline';

export const KINDS: readonly SplineKind[] = ['cardinal', 'blended-parabola', 'b-spline', 'bezier'];
export const ENDS: readonly Ends[] = ['reflect', 'duplicate', 'none'];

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
