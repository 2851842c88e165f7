// Builds the app once and serves it with `vite preview` on a free loopback port for the browser tests.
import type { TestProject } from 'vitest/node';
import { findChromium, HOW_TO_GET_CHROMIUM } from '../../scripts/find-chromium.mjs';
import { serveBuiltApp } from '../../scripts/serve-app.mjs';

declare module 'vitest' {
  export interface ProvidedContext {
    baseURL: string;
    /** The folder of the test build the server at baseURL serves. */
    appDir: string;
    chromiumPath: string;
  }
}

let close: (() => Promise<void>) | undefined;

export async function setup(project: TestProject): Promise<void> {
  const chromium = findChromium();
  // Fail loudly, never skip: the browser tests are part of `npm test`.
  if (!chromium) throw new Error(HOW_TO_GET_CHROMIUM);
  const app = await serveBuiltApp();
  close = app.close;
  project.provide('baseURL', app.url);
  project.provide('appDir', app.outDir);
  project.provide('chromiumPath', chromium);
}

export async function teardown(): Promise<void> {
  await close?.();
}
