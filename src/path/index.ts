// What the other folders use from the derived path: the geometry the document implies.
export { sameCurve, splineOptions } from './splineOptions';
