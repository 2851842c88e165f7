// Work that only matters later (the service worker, a decoder fetched ahead of its first use) runs once
// the page has loaded and the main thread is idle, so it never holds up the start.

/** Runs `work` once the page has loaded and the main thread is idle (within 2 s of the load at the latest). */
export function whenIdleAfterLoad(work: () => void): void {
  const idle = (): void => {
    if (typeof requestIdleCallback === 'function') requestIdleCallback(work, { timeout: 2000 });
    else setTimeout(work, 0);
  };
  if (document.readyState === 'complete') idle();
  else window.addEventListener('load', idle, { once: true });
}
