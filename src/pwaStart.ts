import { whenIdleAfterLoad } from './ui/whenIdleAfterLoad';

/**
 * Whether this page registers the service worker, by the build's mode: the product build (`production`)
 * does; the dev server (`development`) never does (it serves modules, not the precached build); the test
 * build (`test`) only when the page's URL asks for it with `?sw`, so that the browser tests that do not
 * test offline use run without a worker between them and the server. (The mode, not `DEV`: a build run
 * under Vitest has NODE_ENV=test and so `DEV` true.)
 */
export function wantsServiceWorker(url: URL, mode: string, hasWorkers: boolean): boolean {
  if (!hasWorkers) return false;
  return mode === 'production' || (mode === 'test' && url.searchParams.has('sw'));
}

/**
 * Registers the service worker, where wanted, and shows the update prompt when a new deployment is
 * waiting. The registration code (workbox-window) is loaded after the page has loaded, when the main thread
 * is idle: the worker only matters for the next visit, so it must not hold up this one's start (web.dev,
 * "Service worker registration": register after the load event).
 */
export function startPwa(): void {
  const url = new URL(window.location.href);
  if (!wantsServiceWorker(url, import.meta.env.MODE, 'serviceWorker' in navigator)) return;
  whenIdleAfterLoad(() => {
    import('./pwaPrompt').then(
      (m) => {
        m.setupPwaPrompt(document.body);
      },
      (error: unknown) => {
        // Offline use and the update prompt are extras: the app works without them.
        console.warn('Pathlab: the service worker could not be set up', error);
      },
    );
  });
}
