export { ENDS, SPLINE_KINDS, type Ends, type Point, type Spline, type SplineKind, type SplineOptions } from './types';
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
