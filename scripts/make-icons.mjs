// `npm run icons`: the web app manifest's PNG icons, drawn from public/favicon.svg by the system Chromium
// (so the icons and the favicon are one drawing). "any" icons are the favicon edge to edge; the maskable
// icon puts its curve inside the central safe zone on the favicon's background colour, as the maskable icon
// spec asks (https://www.w3.org/TR/appmanifest/#icon-masks: a circle of radius 40 % is kept).
import { readFileSync } from 'node:fs';
import { chromium } from 'playwright-core';
import { CHROMIUM_ARGS, findChromium, HOW_TO_GET_CHROMIUM } from './find-chromium.mjs';

const SVG = readFileSync('public/favicon.svg', 'utf8');
const BACKGROUND = '#1d2433';
/** [file, size in px, maskable] */
const ICONS = [
  ['public/icon-192.png', 192, false],
  ['public/icon-512.png', 512, false],
  ['public/icon-maskable-512.png', 512, true],
];

const executablePath = findChromium();
if (!executablePath) {
  console.error(HOW_TO_GET_CHROMIUM);
  process.exit(1);
}
const browser = await chromium.launch({ executablePath, headless: true, args: CHROMIUM_ARGS });
try {
  for (const [file, size, maskable] of ICONS) {
    const page = await browser.newPage({ viewport: { width: size, height: size }, deviceScaleFactor: 1 });
    // The favicon's rounded corners would show as transparent notches under a mask: fill them.
    const inner = maskable ? Math.round(size * 0.7) : size;
    const pad = (size - inner) / 2;
    await page.setContent(
      `<body style="margin:0;background:${maskable ? BACKGROUND : 'transparent'}">` +
        `<div style="position:absolute;left:${pad}px;top:${pad}px;width:${inner}px;height:${inner}px">` +
        SVG.replace('<svg ', `<svg width="${inner}" height="${inner}" `) +
        '</div></body>',
    );
    await page.screenshot({ path: file, omitBackground: !maskable });
    await page.close();
    console.log(`icons: ${file} (${size}×${size}${maskable ? ', maskable' : ''})`);
  }
} finally {
  await browser.close();
}
