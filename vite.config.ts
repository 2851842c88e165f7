import { defineConfig, type Plugin } from 'vite';

/**
 * The Content-Security-Policy of the built app: scripts and styles only from our own files
 * (no inline script, no eval), images also from blob:/data: (PNG export, inlined assets), no plugins,
 * no forms, no <base> games. Added to the built index.html only, because Vite's dev server injects an
 * inline HMR client and inline styles that such a policy (rightly) refuses.
 */
export const CONTENT_SECURITY_POLICY = [
  "default-src 'self'",
  "script-src 'self'",
  "style-src 'self'",
  "img-src 'self' blob: data:",
  "font-src 'self' data:",
  "connect-src 'self'",
  "object-src 'none'",
  "base-uri 'self'",
  "form-action 'none'",
].join('; ');

function contentSecurityPolicy(): Plugin {
  return {
    name: 'pathlab-csp',
    apply: 'build',
    transformIndexHtml: {
      order: 'post',
      handler: () => [
        {
          tag: 'meta',
          attrs: { 'http-equiv': 'Content-Security-Policy', content: CONTENT_SECURITY_POLICY },
          injectTo: 'head-prepend',
        },
      ],
    },
  };
}

export default defineConfig({
  base: './',
  plugins: [contentSecurityPolicy()],
  build: {
    target: 'es2022',
    sourcemap: true,
  },
  // `npm run dev` opens the app in the default browser (where there is one).
  server: { host: '127.0.0.1', open: true },
  preview: { host: '127.0.0.1' },
});
