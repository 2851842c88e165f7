// The path model's math with every curve kind and arc-length method (the typed package's createSpline and
// parameterize), for tests that build a model without the app's chunks.
import { writeMarkers } from '../../src/path/markers';
import type { PathMath } from '../../src/path/pathModel';
import { createSpline, parameterize, sampleSpline } from '../../src/spline';

export const FULL_MATH: PathMath = { createSpline, parameterize, sampleSpline, writeMarkers };
