// Mutation testing of the pure math (https://stryker-mutator.io/docs/stryker-js/configuration/): Stryker
// changes src/spline and src/motion one small edit at a time and runs the unit tests of those folders
// (vitest.mutation.config.ts) against each change; a mutant the tests do not notice "survives".
// `npm run test:mutation` runs it all; `npm run test:mutation -- --mutate src/motion/heading.ts` one file.
/** @type {import('@stryker-mutator/api/core').PartialStrykerOptions} */
export default {
  testRunner: 'vitest',
  vitest: { configFile: 'vitest.mutation.config.ts' },
  mutate: ['src/spline/**/*.ts', 'src/motion/**/*.ts', '!src/**/index.ts', '!src/**/types.ts'],
  coverageAnalysis: 'perTest',
  // A mutant of code that runs when a module loads (a constant table) is "static": every test file would have
  // to reload for it, and with the shared module graph of vitest.mutation.config.ts it would not be seen. Such
  // mutants are reported as ignored, not tested; the README gives their count.
  ignoreStatic: true,
  // Two cores: one test process per core.
  concurrency: 2,
  // Reuses the results of mutants whose code and tests did not change since the last run.
  incremental: true,
  incrementalFile: 'reports/stryker-incremental.json',
  reporters: ['clear-text', 'progress', 'html', 'json'],
  htmlReporter: { fileName: 'reports/mutation/mutation.html' },
  jsonReporter: { fileName: 'reports/mutation/mutation.json' },
  thresholds: { high: 90, low: 80, break: null },
  tempDirName: '.stryker-tmp',
  cleanTempDir: 'always',
};
