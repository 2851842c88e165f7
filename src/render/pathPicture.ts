import type { PathDocument } from '../document';
import type { PathModel } from '../path';
import { isClosed } from '../spline';
import type { PathPicture } from './drawPath';

/** What the static layer and the live region draw of a document: its points and settings, the model's geometry. */
export function pathPicture(doc: PathDocument, model: PathModel): PathPicture {
  const s = doc.settings;
  return {
    points: doc.points,
    closed: isClosed(doc.points.length, s),
    samples: model.samples,
    grain: s.grain,
    markers: model.markers,
    density: s.density,
    markersAlongPath: model.markersAlongPath,
    markerRuns: model.markerRuns,
    showPolygon: s.showPolygon,
    showCurve: s.showCurve,
    showMarkers: s.showMarkers,
  };
}
