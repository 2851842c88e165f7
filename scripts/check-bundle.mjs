// After `vite build`: the product bundle must carry nothing for tests (src/testHook.ts exists only in the
// test build, `vite build --mode test`). Fails the build when the hook's name, the frame log or the frame
// flush shows up in any script or page of the build, or when there is no script to check at all.
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';

const dir = process.argv[2] ?? 'dist';
const FORBIDDEN = ['__pathlab', 'frameTimes', 'frameOptions', 'staticRebuilds', 'getImageData'];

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
  for (const word of FORBIDDEN) if (text.includes(word)) found.push(`${file}: ${word}`);
}
if (found.length > 0) {
  console.error(`The product bundle carries test-only code:\n  ${found.join('\n  ')}`);
  process.exit(1);
}
console.log(`check-bundle: no test hook in the ${checked.length} scripts and pages under ${dir}`);
