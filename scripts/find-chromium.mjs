// Locates a Chromium (or Chrome) binary for the browser tests and benchmarks.
// Order: $CHROMIUM_PATH, Debian's /usr/bin/chromium, then other usual install places.
import { existsSync } from 'node:fs';

export const CANDIDATES = [
  '/usr/bin/chromium',
  '/usr/bin/chromium-browser',
  '/usr/bin/google-chrome',
  '/usr/bin/google-chrome-stable',
  '/snap/bin/chromium',
  '/Applications/Google Chrome.app/Contents/MacOS/Google Chrome',
  '/Applications/Chromium.app/Contents/MacOS/Chromium',
];

/** @returns {string | null} the path of a Chromium binary, or null when none is found. */
export function findChromium() {
  const fromEnv = process.env.CHROMIUM_PATH;
  if (fromEnv && existsSync(fromEnv)) return fromEnv;
  if (fromEnv && !warnedEnv) {
    warnedEnv = true;
    console.warn(`pathlab: CHROMIUM_PATH=${fromEnv} does not exist; looking in the usual places instead.`);
  }
  return CANDIDATES.find((p) => existsSync(p)) ?? null;
}
let warnedEnv = false;

export const HOW_TO_GET_CHROMIUM =
  'No Chromium found for the browser tests. Install one and try again:\n' +
  '  Debian/Ubuntu:  sudo apt-get install chromium   (or run `npm install` as root: it does this for you)\n' +
  '  elsewhere:      install Chrome or Chromium and set CHROMIUM_PATH=/path/to/the/binary';

/** Flags that keep headless Chromium quiet on a machine with no outside network. */
export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];
