// The path model's first-stage math (see firstStage.ts): a chunk of its own, loaded before the first frame
// of a restored path that has a curve. An empty page starts without it: the model's parts (modelParts.ts),
// loaded after its first frame, bring the math of every kind and method.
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
