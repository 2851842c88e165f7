export {
  ENDS,
  SPLINE_KINDS,
  type Ends,
  type Point,
  type Spline,
  type SplineKind,
  type SplineOptions,
  type Tcb,
} from './types';
export { DEFAULT_ALPHA } from './resolveOptions';
export { KNOT_EPSILON } from './catmullRomAlpha';
export {
  B_SPLINE_BASIS,
  BEZIER_BASIS,
  BLENDED_PARABOLA_BASIS,
  DEFAULT_TENSION,
  basisFor,
  cardinalBasis,
  type Basis,
  type BasisRow,
} from './bases';
export { createSpline, splineFromCoefficients } from './createSpline';
export { updateSpline } from './updateSpline';
export { sampleSpline } from './sampleSpline';
export { sampleEqualDistances } from './sampleEqualDistances';
export { segmentCountFor } from './segmentCountFor';
export { isClosed } from './isClosed';
export { affectedSegments, type SegmentRange } from './affectedSegments';
export { bezierControlPoints } from './toBezier';
export {
  ARC_METHODS,
  newArcPoint,
  parameterize,
  parameterizeSteps,
  reparameterize,
  type ArcLength,
  type ArcMethod,
  type ArcPoint,
  type ParameterizeOptions,
} from './parameterize';
export { adaptiveSimpson, type Integrand } from './integrate';
export { gaussLegendreRule } from './gaussLegendreRule';
export { speedIntegral } from './speedIntegral';
export { speedZeros } from './speedZeros';
// The math view's modules (basisMatrix, segmentWindow, segmentForm, jointContinuity, curvature) are not
// re-exported here: the view loads on first use and imports them from their files, so that the bundler
// keeps them out of the initial chunk (a re-export here places them in it).
