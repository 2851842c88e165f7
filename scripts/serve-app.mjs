// Builds the app into a temporary folder and serves it with `vite preview` on a free loopback port.
// Used by the browser tests' global setup, `npm run bench:browser` and `npm run screenshot`.
import { mkdtempSync, rmSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { build, preview } from 'vite';

/** @returns {Promise<number>} a TCP port on 127.0.0.1 that was free a moment ago. */
export function freePort() {
  return new Promise((resolve, reject) => {
    const srv = createServer();
    srv.once('error', reject);
    srv.listen(0, '127.0.0.1', () => {
      const addr = srv.address();
      const port = typeof addr === 'object' && addr ? addr.port : 0;
      srv.close(() => resolve(port));
    });
  });
}

/**
 * Builds the app's test build (`--mode test`: the production build plus the `window.__pathlab` hook the
 * browser tests and benchmarks read, src/testHook.ts) and serves it on 127.0.0.1.
 * @returns {Promise<{ url: string, outDir: string, close: () => Promise<void> }>} the app's URL, the
 *   folder of the build, and a function that stops the server and removes the build.
 */
export async function serveBuiltApp() {
  const outDir = mkdtempSync(join(tmpdir(), 'pathlab-app-'));
  await build({ mode: 'test', logLevel: 'warn', build: { outDir, emptyOutDir: true } });
  const server = await serveFolder(outDir);
  return {
    url: server.url,
    outDir,
    close: async () => {
      await server.close();
      rmSync(outDir, { recursive: true, force: true });
    },
  };
}

/**
 * Serves a built app's folder with `vite preview` (and so with the preview headers of vite.config.ts) on
 * a free port of 127.0.0.1.
 * @param {string} outDir the folder of a build
 * @returns {Promise<{ url: string, close: () => Promise<void> }>} its URL and a function that stops the server
 */
export async function serveFolder(outDir) {
  const port = await freePort();
  const server = await preview({
    logLevel: 'warn',
    build: { outDir },
    preview: { host: '127.0.0.1', port, strictPort: true, open: false },
  });
  return {
    url: `http://127.0.0.1:${port}/`,
    close: () => new Promise((resolve) => server.httpServer.close(() => resolve(undefined))),
  };
}
