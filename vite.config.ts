import { defineConfig, type Plugin } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';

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
  "worker-src 'self'",
  "manifest-src 'self'",
].join('; ');

/**
 * Headers the servers send with every response: no other origin may frame the app (clickjacking). A
 * `<meta>` CSP cannot carry `frame-ancestors` (CSP Level 3: the directive is ignored in a meta policy), so it has to be a header;
 * `X-Frame-Options: DENY` says the same to browsers without CSP 2. A static host sets the same headers
 * (public/_headers, README "Deployment").
 */
export const FRAME_HEADERS = {
  'Content-Security-Policy': "frame-ancestors 'none'",
  'X-Frame-Options': 'DENY',
} as const;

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

/**
 * Offline and installable: a web app manifest with the icons (scripts/make-icons.mjs) and a Workbox service
 * worker that precaches the built app, so after one visit it loads with the network off. Prompt mode: a new
 * deployment waits until the user chooses "Reload" (src/pwaPrompt.ts registers the worker).
 */
const pwa = VitePWA({
  registerType: 'prompt',
  injectRegister: false,
  includeAssets: ['favicon.svg'],
  manifest: {
    name: 'Pathlab',
    short_name: 'Pathlab',
    description: 'Draw a motion path with exact splines and drive a sprite along it.',
    start_url: './',
    scope: './',
    display: 'standalone',
    background_color: '#1d2433',
    theme_color: '#1d2433',
    icons: [
      { src: 'icon-192.png', sizes: '192x192', type: 'image/png' },
      { src: 'icon-512.png', sizes: '512x512', type: 'image/png' },
      { src: 'icon-maskable-512.png', sizes: '512x512', type: 'image/png', purpose: 'maskable' },
    ],
  },
  workbox: {
    globPatterns: ['**/*.{js,css,html,svg,png,webmanifest}'],
    // Every navigation (with a share link's hash, or the test build's ?sw flag) opens the one page.
    navigateFallback: 'index.html',
    ignoreURLParametersMatching: [/^sw$/],
    cleanupOutdatedCaches: true,
  },
});

export default defineConfig({
  base: './',
  plugins: [contentSecurityPolicy(), pwa],
  build: {
    target: 'es2022',
    // Terser at two passes packs the initial JavaScript about 260 bytes (0.9 %) tighter than the default minifier.
    minify: 'terser',
    terserOptions: { compress: { passes: 2 } },
    sourcemap: true,
    // No modulepreload polyfill in the initial JavaScript: Chrome, Edge, Firefox 115+ and Safari 17+ preload
    // modules themselves, and a browser without it (an older Safari) still loads every module, only later.
    modulePreload: { polyfill: false },
    rolldownOptions: {
      // Our own modules run nothing when imported (main.ts, the entry, does the wiring; no src module is
      // imported for its side effects alone), so a module none of whose exports are used is left out. Without
      // this a folder's index.ts, by re-exporting, would pull into the initial JavaScript every module it
      // names, even one only a chunk loaded on first use needs. Style sheets and packages keep their side
      // effects.
      treeshake: { moduleSideEffects: (id: string) => !/\/src\/.*\.ts$/.test(id) },
    },
  },
  // `npm run dev` opens the app in the default browser (where there is one).
  server: { host: '127.0.0.1', open: true, headers: FRAME_HEADERS },
  preview: { host: '127.0.0.1', headers: FRAME_HEADERS },
});
