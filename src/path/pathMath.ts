// The path model's first-stage math (see firstStage.ts): a chunk of its own, fetched while a saved path is
// read (main.ts) so that a restored path with a curve has it for its first frame. An empty page starts
// without it: its curves come with the model's parts (modelParts.ts), after the first frame.
import { parameterizeWith } from '../spline/arcMethods';
import { createSplineWith } from '../spline/createSplineWith';
import { GAUSS_MEASURE } from '../spline/gaussMeasure';
import type { Measure } from '../spline/measure';
import { sampleSpline } from '../spline/sampleSpline';
import type { FIRST_STAGE_METHODS } from './firstStage';
import { writeMarkers } from './markers';
import type { PathMath } from './pathModel';

/** A measure for each of FIRST_STAGE_METHODS, and for nothing else. */
const MEASURES: { readonly [M in (typeof FIRST_STAGE_METHODS)[number]]: Measure } = { gauss: GAUSS_MEASURE };

/** createSplineWith no fills, parameterizeWith MEASURES, and the sampling and markers. */
export const FIRST_STAGE_MATH: PathMath = {
  createSpline: (points, options) => createSplineWith({}, points, options),
  parameterize: (spline, options) => parameterizeWith(MEASURES, spline, options),
  sampleSpline,
  writeMarkers,
};
