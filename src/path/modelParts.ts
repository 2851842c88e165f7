// What the path model needs only for a moved point (its few segments recomputed in place), for a large path
// (recomputed in steps, markers deferred to the viewport during a drag), and for the curve kinds and
// arc-length methods that have code of their own (natural, Kochanek–Bartels, Catmull-Rom with α > 0;
// Simpson, chords): a chunk loaded after the first frame (src/afterFirstFrame.ts), or before it for a
// restored path that needs it (main.ts). Until the model has them, every change is a full recompute in one
// task, with the first stage's math (pathMath.ts) when the model has it, or else of the points only.
import {
  affectedSegments,
  createSpline,
  parameterize,
  parameterizeSteps,
  reparameterize,
  sampleSpline,
  updateSpline,
} from '../spline';
import { writeMarkers } from './markers';
import { allMarkersSteps, markersChangeSteps, writeMarkersSteps } from './markerSteps';
import type { PathMath } from './pathModel';
import { resample } from './resample';
import { markVisibleSegments, prepareFlags, viewportMarkers } from './visibleMarkers';

/**
 * The functions of MODEL_PARTS, as the path model calls them: a PathMath whose createSpline has every curve
 * kind and whose parameterize has every arc-length method, and the rest.
 */
export interface ModelParts extends PathMath {
  readonly affectedSegments: typeof affectedSegments;
  readonly updateSpline: typeof updateSpline;
  /**
   * A new table for a spline that reuses the previous one outside segments first … last (inclusive, may
   * wrap); with `consume`, built in the previous table's arrays.
   */
  readonly reparameterize: typeof reparameterize;
  readonly parameterizeSteps: typeof parameterizeSteps;
  readonly resample: typeof resample;
  readonly writeMarkersSteps: typeof writeMarkersSteps;
  readonly allMarkersSteps: typeof allMarkersSteps;
  readonly markersChangeSteps: typeof markersChangeSteps;
  readonly markVisibleSegments: typeof markVisibleSegments;
  readonly viewportMarkers: typeof viewportMarkers;
  readonly prepareFlags: typeof prepareFlags;
}

export const MODEL_PARTS: ModelParts = {
  createSpline,
  parameterize,
  sampleSpline,
  writeMarkers,
  affectedSegments,
  updateSpline,
  reparameterize,
  parameterizeSteps,
  resample,
  writeMarkersSteps,
  allMarkersSteps,
  markersChangeSteps,
  markVisibleSegments,
  viewportMarkers,
  prepareFlags,
};
