import { defineConfig } from 'vitest/config';

/**
 * `npm run test:soak`: the long browser runs (tests/e2e/*.soak.ts), against the same test build and
 * Chromium as the browser project of vitest.config.ts, kept out of `npm test`.
 */
export default defineConfig({
  test: {
    name: 'soak',
    environment: 'node',
    include: ['tests/e2e/**/*.soak.ts'],
    globalSetup: ['tests/e2e/globalSetup.ts'],
    hookTimeout: 120_000,
    fileParallelism: false,
  },
});
