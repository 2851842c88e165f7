// Code needed only sometimes (a dialog, a table, a link's decoder) is a chunk of its own, imported the first
// time it is used, so the initial JavaScript stays small. A chunk that cannot be fetched (offline before the
// service worker has stored the app, a deployment replaced while the page was open) must not fail silently:
// the user is told what did not load and that trying again may help.

/** The sentence shown when `what` (e.g. "The help sheet") could not be loaded because of `error`. */
export function loadFailure(what: string, error: unknown): string {
  const detail = error instanceof Error ? error.message : String(error);
  return (
    `${what} could not be loaded (${detail}). Pathlab fetches this part on first use: check the network ` +
    'connection, or reload the page, and try again.'
  );
}

/**
 * A loader of `load()`'s module: the first call imports it, later calls share that import. When the import
 * fails, `say` gets loadFailure's sentence, the call resolves to null, and the next call tries again.
 */
export function onFirstUse<T>(
  load: () => Promise<T>,
  what: string,
  say: (text: string) => void,
): () => Promise<T | null> {
  let pending: Promise<T> | null = null;
  return async () => {
    pending ??= load();
    try {
      return await pending;
    } catch (error) {
      pending = null;
      say(loadFailure(what, error));
      return null;
    }
  };
}
