// Builds the app once and serves it with `vite preview` on a free loopback port for the browser tests.
import { createServer as createNetServer } from 'node:net';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { build, preview, type PreviewServer } from 'vite';
import type { TestProject } from 'vitest/node';
import { findChromium, HOW_TO_GET_CHROMIUM } from '../../scripts/find-chromium.mjs';

declare module 'vitest' {
  export interface ProvidedContext {
    baseURL: string;
    chromiumPath: string;
  }
}

function freePort(): Promise<number> {
  return new Promise((resolve, reject) => {
    const srv = createNetServer();
    srv.once('error', reject);
    srv.listen(0, '127.0.0.1', () => {
      const addr = srv.address();
      const port = typeof addr === 'object' && addr ? addr.port : 0;
      srv.close(() => resolve(port));
    });
  });
}

let server: PreviewServer | undefined;
let outDir: string | undefined;

export async function setup(project: TestProject): Promise<void> {
  const chromium = findChromium();
  // Fail loudly, never skip: the browser tests are part of `npm test`.
  if (!chromium) throw new Error(HOW_TO_GET_CHROMIUM);

  outDir = mkdtempSync(join(tmpdir(), 'pathlab-e2e-'));
  await build({ logLevel: 'warn', build: { outDir, emptyOutDir: true } });
  const port = await freePort();
  server = await preview({
    logLevel: 'warn',
    build: { outDir },
    preview: { host: '127.0.0.1', port, strictPort: true, open: false },
  });
  project.provide('baseURL', `http://127.0.0.1:${port}/`);
  project.provide('chromiumPath', chromium);
}

export async function teardown(): Promise<void> {
  if (server) await new Promise<void>((resolve) => server!.httpServer.close(() => resolve()));
  if (outDir) rmSync(outDir, { recursive: true, force: true });
}
