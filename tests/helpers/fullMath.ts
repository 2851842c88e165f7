// The path model's math with every curve kind and arc-length method, for tests that build a model without
// the app's chunks: the model's parts are a PathMath of them all (the typed package's createSpline and
// parameterize, the sampling and the markers).
import { MODEL_PARTS } from '../../src/path/modelParts';
import type { PathMath } from '../../src/path/pathModel';

export const FULL_MATH: PathMath = MODEL_PARTS;
