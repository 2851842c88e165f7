// The unit tests Stryker runs against each mutant (stryker.config.mjs): only those of the pure math in
// src/spline and src/motion, in Node, so that a mutant costs one run of these files and nothing else.
import { relative, resolve } from 'node:path';
import { defineConfig } from 'vitest/config';
import { BaseSequencer, type TestSpecification } from 'vitest/node';

/**
 * Stryker stops a mutant's run at the first failing test, so a killed mutant costs the test files run before
 * that failure. Files that failed in the previous run go first (the next mutant is usually in the same
 * function, killed by the same tests), then the quickest; Vitest's default runs the slowest first.
 */
class QuickFirstSequencer extends BaseSequencer {
  override sort(files: TestSpecification[]): Promise<TestSpecification[]> {
    const results = (file: TestSpecification) =>
      this.ctx.cache.getFileTestResults(`${file.project.name}:${relative(this.ctx.config.root, file.moduleId)}`);
    return Promise.resolve(
      [...files].sort((a, b) => {
        const ra = results(a);
        const rb = results(b);
        if (ra?.failed !== rb?.failed) return ra?.failed ? -1 : 1;
        return (ra?.duration ?? 0) - (rb?.duration ?? 0);
      }),
    );
  }
}

/**
 * MUTATION_RUNS_CAP=n caps every property test at n runs (tests/helpers/cappedFastCheck.ts): a weaker suite,
 * whose score is a lower bound of the full suite's. Unset, the tests run as written.
 */
const runsCap = Number(process.env.MUTATION_RUNS_CAP);

export default defineConfig({
  resolve:
    runsCap > 0
      ? {
          alias: [
            { find: /^fast-check$/, replacement: resolve(import.meta.dirname, 'tests/helpers/cappedFastCheck.ts') },
          ],
        }
      : {},
  test: {
    environment: 'node',
    include: ['tests/spline/**/*.test.ts', 'tests/motion/**/*.test.ts'],
    // Stryker's coverage instrumentation and a shared machine slow the property tests well past Vitest's
    // 5 s default; Stryker sets its own timeout per mutant from the initial run's timings.
    testTimeout: 60_000,
    // One module graph for all test files instead of a fresh one per file: the modules under test are pure, and
    // re-importing them (instrumented) for each of ~40 files cost most of every mutant's run (one worker:
    // 72.6 s isolated, 11.3 s shared, `npx vitest run -c vitest.mutation.config.ts --pool threads
    // --maxWorkers 1 [--no-]isolate`).
    isolate: false,
    sequence: { sequencer: QuickFirstSequencer },
  },
});
