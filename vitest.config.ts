import { availableParallelism } from 'node:os';
import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    projects: [
      {
        test: {
          name: 'unit',
          environment: 'node',
          // Every core: Vitest's default leaves one free (one worker on a 2-core machine, every unit file one
          // after the other), but the unit files are pure computation and nothing else runs beside them (the
          // browser files run afterwards, one at a time).
          maxWorkers: availableParallelism(),
          include: ['tests/**/*.test.ts'],
          exclude: ['tests/e2e/**'],
          benchmark: { include: ['bench/**/*.bench.ts'] },
        },
      },
      {
        test: {
          name: 'browser',
          environment: 'node',
          include: ['tests/e2e/**/*.test.ts'],
          globalSetup: ['tests/e2e/globalSetup.ts'],
          testTimeout: 60_000,
          hookTimeout: 120_000,
          // One Chromium at a time: the machine has two cores.
          fileParallelism: false,
        },
      },
    ],
  },
});
