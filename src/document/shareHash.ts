// Whether a URL hash carries a share link's document, and the hash without it: the small part of share
// links the page needs at start (share.ts, which encodes and decodes documents, loads only when a link is
// opened or made).

/** The hash parameter that carries the document. */
export const SHARE_PARAM = 'doc';

/** The hash's `doc` parameter, or null when it has none (an ordinary URL, or a hash used for anything else). */
export function shareData(hash: string): string | null {
  const h = hash.startsWith('#') ? hash.slice(1) : hash;
  for (const part of h.split('&')) {
    const eq = part.indexOf('=');
    if (eq > 0 && part.slice(0, eq) === SHARE_PARAM) return part.slice(eq + 1);
  }
  return null;
}

/**
 * The hash without its `doc` parameter ('' when nothing else is left), so that opening a link keeps
 * whatever else the hash carries: `#a=1&doc=…` → `#a=1`.
 */
export function withoutShareData(hash: string): string {
  const h = hash.startsWith('#') ? hash.slice(1) : hash;
  const rest = h.split('&').filter((part) => {
    const eq = part.indexOf('=');
    return !(eq > 0 && part.slice(0, eq) === SHARE_PARAM) && part !== '';
  });
  return rest.length ? `#${rest.join('&')}` : '';
}
