import type { Settings } from '../document/types';
import type { SplineOptions } from '../spline/types';

/** The spline options a document's settings ask for: the one mapping the path model and the exports use. */
export function splineOptions(settings: Settings): SplineOptions {
  return { kind: settings.kind, tension: settings.tension, closed: settings.closed, ends: settings.ends };
}

/** Whether two settings make the same curve from the same points (kind, tension, closed, ends). */
export function sameCurve(a: Settings, b: Settings): boolean {
  return a.kind === b.kind && a.tension === b.tension && a.closed === b.closed && a.ends === b.ends;
}
