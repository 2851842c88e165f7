/**
 * Runs `work` once the page has loaded and the main thread is idle (within `timeout` ms of the load at the
 * latest, default 2 s): for start-up work the first frame does not need.
 */
export function whenIdleAfterLoad(work: () => void, timeout = 2000): void {
  const idle = (): void => {
    if (typeof requestIdleCallback === 'function') requestIdleCallback(work, { timeout });
    else setTimeout(work, 0);
  };
  if (document.readyState === 'complete') idle();
  else window.addEventListener('load', idle, { once: true });
}
