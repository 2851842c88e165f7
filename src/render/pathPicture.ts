import type { PathDocument } from '../document';
import type { PathModel } from '../path';
import { isClosed } from '../spline';
import type { PathPicture } from './drawPath';

/**
 * The arc length between consecutive markers along the path (marker k at k · length / (density · segments),
 * as PathModel writes them), 0 when they are not along the path.
 */
function markerSpacing(model: PathModel, density: number): number {
  const segments = model.spline.segmentCount;
  return model.markersAlongPath && density > 0 && segments > 0 ? model.arc.length / (density * segments) : 0;
}

/** What the static layer and the live region draw of a document: its points and settings, the model's geometry. */
export function pathPicture(doc: PathDocument, model: PathModel): PathPicture {
  const s = doc.settings;
  return {
    points: doc.points,
    closed: isClosed(doc.points.length, s),
    samples: model.samples,
    coefficients: model.spline.coefficients,
    grain: s.grain,
    markers: model.markers,
    density: s.density,
    markersAlongPath: model.markersAlongPath,
    markerSpacing: markerSpacing(model, s.density),
    markerRuns: model.markerRuns,
    markerStride: model.markerStride,
    showPolygon: s.showPolygon,
    showCurve: s.showCurve,
    showMarkers: s.showMarkers,
  };
}
