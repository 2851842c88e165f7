import { resolve } from 'node:path';
import { defineConfig } from 'vite';

/**
 * `npm run build:lib` (scripts/build-lib.mjs): src/spline and src/motion as an ES module package with no
 * dependencies, one entry per folder index (what the folders document as their API), the code they share
 * in a common chunk. Minified, with source maps that point back at the TypeScript.
 */
export default defineConfig({
  publicDir: false,
  build: {
    target: 'es2022',
    outDir: 'packages/pathlab-math/dist',
    emptyOutDir: true,
    sourcemap: true,
    minify: true,
    lib: {
      entry: {
        spline: resolve(import.meta.dirname, 'src/spline/index.ts'),
        motion: resolve(import.meta.dirname, 'src/motion/index.ts'),
      },
      formats: ['es'],
    },
    rolldownOptions: { output: { chunkFileNames: 'shared-[hash].js' } },
  },
});
