// What the path model needs only for a moved point (its few segments recomputed in place), for a large path
// (recomputed in steps, markers deferred to the viewport during a drag), and for the curve kinds and
// arc-length methods that have code of their own (natural, Kochanek–Bartels, Catmull-Rom with α > 0;
// Simpson, chords): a chunk loaded after the first frame (src/afterFirstFrame.ts), or before it for a
// restored path that needs it (main.ts). Until the model has them, every change is a full recompute in one
// task, with the kinds and methods the model was made with.
import {
  affectedSegments,
  createSpline,
  parameterize,
  parameterizeSteps,
  reparameterize,
  updateSpline,
} from '../spline';
import { writeMarkersSteps } from './markerSteps';
import { resample } from './resample';
import { markerRuns, markVisibleSegments } from './visibleMarkers';

/** The functions of MODEL_PARTS, as the path model calls them. */
export interface ModelParts {
  /** Every curve kind's createSpline. */
  readonly createSpline: typeof createSpline;
  /** Every arc-length method's parameterize. */
  readonly parameterize: typeof parameterize;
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
  readonly markerRuns: typeof markerRuns;
  readonly markVisibleSegments: typeof markVisibleSegments;
}

export const MODEL_PARTS: ModelParts = {
  createSpline,
  parameterize,
  affectedSegments,
  updateSpline,
  reparameterize,
  parameterizeSteps,
  resample,
  writeMarkersSteps,
  markerRuns,
  markVisibleSegments,
};
