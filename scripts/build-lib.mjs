// `npm run build:lib`: the math (src/spline, src/motion) as the ES module package in packages/pathlab-math:
// the bundle by Vite's library mode (vite.lib.config.ts), type declarations by tsc (tsconfig.lib.json),
// and a root entry that re-exports both folders. Prints the package's size, minified and gzipped.
import { execFileSync } from 'node:child_process';
import { readdirSync, readFileSync, writeFileSync, existsSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { build } from 'vite';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..');
export const PACKAGE_DIR = join(ROOT, 'packages', 'pathlab-math');
const ENTRIES = ['spline', 'motion'];

/** Every file under `dir` whose name ends with `suffix`, recursively. */
function filesUnder(dir, suffix) {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const path = join(dir, e.name);
    if (e.isDirectory()) return filesUnder(path, suffix);
    return e.name.endsWith(suffix) ? [path] : [];
  });
}

/**
 * tsc writes the source's extensionless imports (`from './types'`, resolved by Vite's bundler resolution)
 * into the declarations; Node's ESM resolution, which a consumer's `moduleResolution: node16/nodenext`
 * follows, needs the file: './types.js' or './spline/index.js'.
 */
function addExtensions(typesDir) {
  for (const file of filesUnder(typesDir, '.d.ts')) {
    const text = readFileSync(file, 'utf8').replace(
      /(from\s+|import\()(['"])(\.{1,2}\/[^'"]*)\2/g,
      (all, head, q, spec) => {
        if (/\.js$/.test(spec)) return all;
        const base = resolve(dirname(file), spec);
        if (existsSync(`${base}.d.ts`)) return `${head}${q}${spec}.js${q}`;
        if (existsSync(join(base, 'index.d.ts'))) return `${head}${q}${spec}/index.js${q}`;
        throw new Error(`build-lib: cannot resolve ${spec} in ${file}`);
      },
    );
    writeFileSync(file, text);
  }
}

/**
 * Builds the package's dist/ under `packageDir`.
 * @param {string} packageDir the package folder (its package.json names the files built here)
 * @returns {Promise<{ files: Record<string, { bytes: number, gzip: number }>, gzip: number }>} each
 *   script's size and gzipped size, and the gzipped total of all scripts (bytes)
 */
export async function buildLib(packageDir = PACKAGE_DIR) {
  const outDir = join(packageDir, 'dist');
  await build({
    configFile: join(ROOT, 'vite.lib.config.ts'),
    root: ROOT,
    logLevel: 'warn',
    build: { outDir, emptyOutDir: true },
  });
  const typesDir = join(outDir, 'types');
  execFileSync(
    process.execPath,
    [join(ROOT, 'node_modules/typescript/bin/tsc'), '-p', join(ROOT, 'tsconfig.lib.json'), '--outDir', typesDir],
    {
      stdio: 'inherit',
    },
  );
  addExtensions(typesDir);
  // The root entry: both folders' APIs (their names do not overlap; tsc checks that below in the test).
  writeFileSync(join(outDir, 'index.js'), ENTRIES.map((e) => `export * from './${e}.js';\n`).join(''));
  writeFileSync(join(typesDir, 'index.d.ts'), ENTRIES.map((e) => `export * from './${e}/index.js';\n`).join(''));
  const files = {};
  let gzip = 0;
  for (const file of filesUnder(outDir, '.js')) {
    const bytes = readFileSync(file);
    const zipped = gzipSync(bytes, { level: 9 }).length;
    files[file.slice(outDir.length + 1)] = { bytes: bytes.length, gzip: zipped };
    gzip += zipped;
  }
  return { files, gzip };
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const { files, gzip } = await buildLib();
  for (const [name, size] of Object.entries(files))
    console.log(`  ${name.padEnd(24)} ${size.bytes} B, gzip ${size.gzip} B`);
  console.log(
    `build-lib: ${PACKAGE_DIR}/dist: all scripts minified ${Object.values(files).reduce((s, f) => s + f.bytes, 0)} B, gzip ${gzip} B`,
  );
}
