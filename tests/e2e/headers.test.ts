// Framing is refused by header (a <meta> policy cannot carry frame-ancestors): `vite preview`, which serves
// the test build, and the dev server both send the frame headers with every response.
import { describe, expect, inject, it } from 'vitest';
import { createServer } from 'vite';
import { freePort } from '../../scripts/serve-app.mjs';

const FRAME = { 'content-security-policy': "frame-ancestors 'none'", 'x-frame-options': 'DENY' };

async function frameHeaders(url: string): Promise<Record<string, string | null>> {
  const response = await fetch(url);
  expect(response.ok).toBe(true);
  return {
    'content-security-policy': response.headers.get('content-security-policy'),
    'x-frame-options': response.headers.get('x-frame-options'),
  };
}

describe('frame headers', () => {
  it('vite preview sends them with the page, a script and the service worker', async () => {
    const base = inject('baseURL');
    const html = await (await fetch(base)).text();
    const script = /src="\.\/(assets\/[^"]+\.js)"/.exec(html)?.[1];
    expect(script).toBeDefined();
    for (const path of ['', script!, 'sw.js']) expect(await frameHeaders(new URL(path, base).href)).toEqual(FRAME);
  });

  it('the dev server sends them', async () => {
    const port = await freePort();
    const server = await createServer({ logLevel: 'warn', server: { port, strictPort: true, open: false } });
    await server.listen();
    try {
      expect(await frameHeaders(`http://127.0.0.1:${port}/`)).toEqual(FRAME);
    } finally {
      await server.close();
    }
  });
});
