// After `vite build`: the product bundle must carry nothing for tests (src/testHook.ts exists only in the
// test build, `vite build --mode test`). Fails the build when the hook's name, the frame log or the frame
// flush's switch shows up in any script or page of the build, or when there is no script to check at all. Then it
// prints the initial JavaScript (what index.html loads before anything is used: its module scripts and
// their modulepreloads) gzipped, and fails when that is over INITIAL_BUDGET_BYTES; chunks loaded on first
// use (dynamic import()) are listed apart. It also prints what a restored path's first frame waits for
// besides: the path model's first-stage math (pathMath-*.js) and the chunks it imports.
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { gzipSync } from 'node:zlib';

/** Budget of the initial JavaScript, bytes of gzip (level 9): 30 kB. */
const INITIAL_BUDGET_BYTES = 30_000;

const dir = process.argv[2] ?? 'dist';
/**
 * The test hook's names. Its frame flush (a 1-pixel getImageData) lives in testHook.ts beside them, so these
 * catch it too; getImageData itself is not forbidden, as drawing dense points composites stamps read from a
 * canvas and Mediabunny reads a canvas's pixels to build a video frame.
 */
const FORBIDDEN = ['__pathlab', 'frameTimes', 'frameOptions', 'staticRebuilds'];

/** Every .js, .mjs and .html file under `root`, recursively (source maps hold source text, not code). */
function files(root) {
  return readdirSync(root, { withFileTypes: true }).flatMap((e) => {
    const path = join(root, e.name);
    if (e.isDirectory()) return files(path);
    return /\.(m?js|html)$/.test(e.name) ? [path] : [];
  });
}

const checked = files(dir);
if (!checked.some((f) => /\.m?js$/.test(f))) {
  console.error(`check-bundle: no script found under ${dir}: nothing was checked.`);
  process.exit(1);
}
const found = [];
for (const file of checked) {
  const text = readFileSync(file, 'utf8');
  for (const word of FORBIDDEN) {
    if (text.includes(word)) found.push(`${file}: ${word}`);
  }
}
if (found.length > 0) {
  console.error(`The product bundle carries test-only code:\n  ${found.join('\n  ')}`);
  process.exit(1);
}
console.log(`check-bundle: no test hook in the ${checked.length} scripts and pages under ${dir}`);

const gzipBytes = (file) => gzipSync(readFileSync(file), { level: 9 }).length;
const kB = (bytes) => `${(bytes / 1000).toFixed(1)} kB`;
const html = readFileSync(join(dir, 'index.html'), 'utf8');
const initial = [
  ...html.matchAll(/<script[^>]*type="module"[^>]*src="([^"]+)"/g),
  ...html.matchAll(/<link[^>]*rel="modulepreload"[^>]*href="([^"]+)"/g),
].map((m) => join(dir, m[1].replace(/^\//, '')));
if (initial.length === 0) {
  console.error(`check-bundle: ${dir}/index.html loads no module script: nothing to measure.`);
  process.exit(1);
}
const initialBytes = initial.reduce((sum, file) => sum + gzipBytes(file), 0);
const lazy = checked.filter((f) => /\.m?js$/.test(f) && !initial.includes(f) && f.includes('assets'));
const lazyText = lazy.map((f) => `${f.replace(/^.*\//, '')} ${kB(gzipBytes(f))}`).join(', ');
console.log(
  `check-bundle: initial JavaScript ${kB(initialBytes)} gzip (budget ${kB(INITIAL_BUDGET_BYTES)}); ` +
    `loaded on first use: ${lazy.length ? lazyText : 'nothing'}`,
);

/** `file` and every chunk it imports statically, transitively (Rolldown writes `from"./name.js"`). */
function withImports(file, seen = new Set()) {
  if (seen.has(file)) return seen;
  seen.add(file);
  const text = readFileSync(file, 'utf8');
  for (const m of text.matchAll(/(?:^|[;\n])\s*import\s*(?:[\w$*{}\s,]*from\s*)?"(\.\/[^"]+\.js)"/g)) {
    withImports(join(file, '..', m[1]), seen);
  }
  return seen;
}
const pathMath = lazy.find((f) => /\/pathMath-[\w-]+\.js$/.test(f));
if (!pathMath) {
  console.error('check-bundle: no pathMath-*.js chunk: a restored path has nothing to wait for?');
  process.exit(1);
}
const restoredExtra = [...withImports(pathMath)].filter((f) => !initial.includes(f));
const restoredBytes = restoredExtra.reduce((sum, file) => sum + gzipBytes(file), 0);
console.log(
  `check-bundle: before a restored path's first frame ${kB(initialBytes + restoredBytes)} gzip (the initial ` +
    `JavaScript and ${restoredExtra.map((f) => f.replace(/^.*\//, '')).join(', ')}, ${kB(restoredBytes)})`,
);
if (initialBytes > INITIAL_BUDGET_BYTES) {
  console.error(
    `check-bundle: the initial JavaScript is over its budget by ${kB(initialBytes - INITIAL_BUDGET_BYTES)}.`,
  );
  process.exit(1);
}
