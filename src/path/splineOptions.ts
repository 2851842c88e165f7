import type { ControlPoint, Settings } from '../document/types';
import type { SplineOptions, Tcb } from '../spline/types';

/**
 * The spline options a document's settings (and, for Kochanek–Bartels, its points' own overrides) ask for:
 * the one mapping the path model and the exports use.
 * @param points the document's control points; their `tcb` overrides become the `tcb` option.
 */
export function splineOptions(settings: Settings, points?: readonly ControlPoint[]): SplineOptions {
  const options: SplineOptions = {
    kind: settings.kind,
    tension: settings.tension,
    closed: settings.closed,
    ends: settings.ends,
    alpha: settings.alpha,
    kb: { tension: settings.kbTension, continuity: settings.kbContinuity, bias: settings.kbBias },
  };
  if (settings.kind === 'kochanek-bartels' && points?.some((p) => p.tcb !== undefined)) {
    options.tcb = points.map((p): Tcb | undefined => p.tcb);
  }
  return options;
}

/** Whether two settings make the same curve from the same points (kind, tension, closed, ends, α, TCB). */
export function sameCurve(a: Settings, b: Settings): boolean {
  return (
    a.kind === b.kind &&
    a.tension === b.tension &&
    a.closed === b.closed &&
    a.ends === b.ends &&
    a.alpha === b.alpha &&
    a.kbTension === b.kbTension &&
    a.kbContinuity === b.kbContinuity &&
    a.kbBias === b.kbBias
  );
}
