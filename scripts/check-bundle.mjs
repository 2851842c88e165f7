// After `vite build`: the product bundle must carry nothing for tests (src/testHook.ts exists only in the
// test build, `vite build --mode test`). Fails the build when the hook's name or the frame log shows up.
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';

const dir = join(process.argv[2] ?? 'dist', 'assets');
const FORBIDDEN = ['__pathlab', 'frameTimes', 'staticRebuilds'];
const found = [];
for (const name of readdirSync(dir).filter((n) => n.endsWith('.js'))) {
  const text = readFileSync(join(dir, name), 'utf8');
  for (const word of FORBIDDEN) if (text.includes(word)) found.push(`${name}: ${word}`);
}
if (found.length > 0) {
  console.error(`The product bundle carries test-only code:\n  ${found.join('\n  ')}`);
  process.exit(1);
}
console.log(`check-bundle: no test hook in ${dir}`);
