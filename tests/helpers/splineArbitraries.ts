import fc from 'fast-check';
import type { Ends, SplineKind, SplineOptions, Tcb } from '../../src/spline';
import { ENDS as ALL_ENDS, SPLINE_KINDS } from '../../src/spline/types';

export const KINDS: readonly SplineKind[] = SPLINE_KINDS;
export const ENDS: readonly Ends[] = ALL_ENDS;

/** A TCB value: the range ends and 0 (where chord weights vanish or the curve is Catmull-Rom) and between. */
const tcbValue = fc.constantFrom(-1, -0.5, 0, 0.25, 1);

/** Kochanek–Bartels parameters, each one given or left out. */
export const tcbArb: fc.Arbitrary<Tcb> = fc.record(
  { tension: tcbValue, continuity: tcbValue, bias: tcbValue },
  { requiredKeys: [] },
);

/**
 * Random spline options of every kind, end mode and closed flag, with the given tension values, and
 * Catmull-Rom α, Kochanek–Bartels `kb` and per-point `tcb` overrides (some points without one).
 */
export function splineOptions(
  tension: fc.Arbitrary<number> = fc.double({ min: -1, max: 2, noNaN: true }),
): fc.Arbitrary<SplineOptions> {
  return fc.record(
    {
      kind: fc.constantFrom(...KINDS),
      tension,
      closed: fc.boolean(),
      ends: fc.constantFrom(...ENDS),
      alpha: fc.constantFrom(0, 0.25, 0.5, 1),
      kb: tcbArb,
      tcb: fc.array(fc.option(tcbArb, { nil: undefined }), { maxLength: 16 }),
    },
    { requiredKeys: ['kind', 'tension', 'closed', 'ends'] },
  );
}
