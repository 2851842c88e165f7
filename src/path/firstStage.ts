// The curve kinds and arc-length methods the path model derives with its first stage's math (pathMath.ts),
// before its parts (modelParts.ts) have loaded: the ones without code of their own.
import type { Settings } from '../document/types';
import { FILLED_KINDS, type ArcMethod, type SplineKind } from '../spline/types';

/** The arc-length methods of the first stage: the default one. */
export const FIRST_STAGE_METHODS = ['gauss'] as const satisfies readonly ArcMethod[];

/** Whether settings `s` (all of them, or a patch) are derived with the first stage's math. */
export function inFirstStage(s: Partial<Settings>): boolean {
  return (
    (s.arcMethod === undefined || (FIRST_STAGE_METHODS as readonly ArcMethod[]).includes(s.arcMethod)) &&
    (s.kind === undefined || !(FILLED_KINDS as readonly SplineKind[]).includes(s.kind))
  );
}
