// The static host's headers (public/_headers) say what vite.config.ts says: the built page's policy with
// frame-ancestors added, and the servers' frame headers.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { CONTENT_SECURITY_POLICY, FRAME_HEADERS } from '../../vite.config';

/** The headers a _headers file sets for `path` (Netlify's format: a path line, then indented headers). */
function headersFor(text: string, path: string): Record<string, string> {
  const out: Record<string, string> = {};
  let current: string | null = null;
  for (const line of text.split('\n')) {
    if (line.trim() === '' || line.startsWith('#')) continue;
    if (!/^\s/.test(line)) {
      current = line.trim();
      continue;
    }
    const colon = line.indexOf(':');
    if (current === path && colon > 0) out[line.slice(0, colon).trim()] = line.slice(colon + 1).trim();
  }
  return out;
}

describe('public/_headers', () => {
  const text = readFileSync('public/_headers', 'utf8');
  const all = headersFor(text, '/*');

  it('parses an empty file to no headers', () => {
    expect(headersFor('', '/*')).toEqual({});
  });

  it('sends the built page’s policy with frame-ancestors, for every path', () => {
    expect(all['Content-Security-Policy']).toBe(
      `${CONTENT_SECURITY_POLICY}; ${FRAME_HEADERS['Content-Security-Policy']}`,
    );
  });

  it('refuses framing with X-Frame-Options as the servers do', () => {
    expect(all['X-Frame-Options']).toBe(FRAME_HEADERS['X-Frame-Options']);
  });

  it('makes the browser check the service worker for a new version on every visit', () => {
    expect(headersFor(text, '/sw.js')['Cache-Control']).toBe('no-cache');
  });
});
