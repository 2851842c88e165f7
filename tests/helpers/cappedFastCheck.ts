// fast-check with every fc.assert capped at MUTATION_RUNS_CAP runs: vitest.mutation.config.ts puts this module
// in place of 'fast-check' when that variable is set, so that a mutant no test kills costs fewer property runs.
// A seeded property run with fewer runs tries the first of the same inputs, so a mutant it kills is killed by
// the full suite too: the score of a capped run is a lower bound of the full suite's.
import real from '../../node_modules/fast-check/lib/fast-check.js';

const cap = Number(process.env.MUTATION_RUNS_CAP);

type Assert = typeof real.assert;
type Property = Parameters<Assert>[0];
type Params = Parameters<Assert>[1];

const assert = ((property: Property, params?: Params) =>
  real.assert(property, { ...params, numRuns: Math.min(params?.numRuns ?? 100, cap) })) as Assert;

export default { ...real, assert };
