// The unit tests Stryker runs against each mutant (stryker.config.mjs): only those of the pure math in
// src/spline and src/motion, in Node, so that a mutant costs one run of these files and nothing else.
import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    environment: 'node',
    include: ['tests/spline/**/*.test.ts', 'tests/motion/**/*.test.ts'],
    // Stryker's coverage instrumentation and a shared machine slow the property tests well past Vitest's
    // 5 s default; Stryker sets its own timeout per mutant from the initial run's timings.
    testTimeout: 60_000,
  },
});
