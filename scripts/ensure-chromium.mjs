// postinstall: make sure the browser tests have a Chromium, as puppeteer fetches its browser at install.
// Where none is found on Debian/Ubuntu as root, installs Debian's `chromium` package with apt-get.
// Anywhere else it prints how to get one and still succeeds, so `npm install` never fails for this.
import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { findChromium, HOW_TO_GET_CHROMIUM } from './find-chromium.mjs';

const found = findChromium();
if (found) {
  console.log(`pathlab: browser tests will use Chromium at ${found}`);
  process.exit(0);
}
if (process.env.PATHLAB_SKIP_CHROMIUM) {
  console.log('pathlab: PATHLAB_SKIP_CHROMIUM is set; not installing Chromium.');
  process.exit(0);
}

const osRelease = existsSync('/etc/os-release') ? readFileSync('/etc/os-release', 'utf8') : '';
const isDebianLike = /^(ID|ID_LIKE)=.*\b(debian|ubuntu)\b/m.test(osRelease);
const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;

if (process.platform === 'linux' && isDebianLike && isRoot) {
  console.log(
    "pathlab: no Chromium found; installing Debian's `chromium` package for the browser tests (apt-get update && apt-get install -y chromium)...",
  );
  const env = { ...process.env, DEBIAN_FRONTEND: 'noninteractive' };
  const update = spawnSync('apt-get', ['update', '-q'], { stdio: 'inherit', env });
  const install =
    update.status === 0 ? spawnSync('apt-get', ['install', '-y', '-q', 'chromium'], { stdio: 'inherit', env }) : update;
  const now = findChromium();
  if (install.status === 0 && now) {
    console.log(`pathlab: installed Chromium at ${now}`);
  } else {
    console.warn('pathlab: installing chromium with apt-get did not succeed.\n' + HOW_TO_GET_CHROMIUM);
  }
  process.exit(0);
}

console.warn('pathlab: ' + HOW_TO_GET_CHROMIUM);
process.exit(0);
