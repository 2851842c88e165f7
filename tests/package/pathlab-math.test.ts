// The math as a package: build it (scripts/build-lib.mjs), `npm pack` it, install the tarball into a fresh
// project with the network off (it has no dependencies), then use it from Node and type-check a TypeScript
// file against it under Node's own ESM resolution.
import { execFileSync } from 'node:child_process';
import { copyFileSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { buildLib, PACKAGE_DIR } from '../../scripts/build-lib.mjs';
import * as spline from '../../src/spline';
import * as motion from '../../src/motion';
import { expectClose } from '../helpers/close';

const POINTS = [
  { x: 0, y: 0 },
  { x: 120, y: 80 },
  { x: 260, y: -40 },
  { x: 400, y: 60 },
];
const npm = process.platform === 'win32' ? 'npm.cmd' : 'npm';
let work = '';
let project = '';

/** What the consumer prints: the same computations as `expected()` below, through the installed package. */
const USE = `
import { createSpline, parameterize, distanceFraction, PROFILE_KINDS } from 'pathlab-math';
import { createSpline as fromSubpath } from 'pathlab-math/spline';
import { createPlayback } from 'pathlab-math/motion';
const points = ${JSON.stringify(POINTS)};
const arc = parameterize(createSpline(points, { kind: 'cardinal', tension: 0.5 }));
const half = arc.at(arc.length / 2);
const line = parameterize(fromSubpath([{ x: 0, y: 0 }, { x: 100, y: 0 }, { x: 200, y: 0 }, { x: 300, y: 0 }], { kind: 'bezier' }));
console.log(JSON.stringify({
  length: arc.length,
  half: [half.x, half.y, half.angle, half.segment, half.u],
  line: [line.length, line.at(150).x, line.at(150).y],
  profiles: PROFILE_KINDS.filter((k) => k !== 'sine-pieces' && k !== 'parabolic').map((kind) => distanceFraction({ kind }, 0.3)),
  playback: typeof createPlayback,
  exports: {
    root: Object.keys(await import('pathlab-math')).sort(),
    spline: Object.keys(await import('pathlab-math/spline')).sort(),
    motion: Object.keys(await import('pathlab-math/motion')).sort(),
  },
}));
`;

/**
 * A consumer's TypeScript: compiles against the package's declarations, and the declarations are real
 * types, not `any`: a wrong kind is an error (an unused @ts-expect-error would be one too).
 */
const CHECK = `
import { createSpline, parameterize, distanceFraction, type ArcPoint, type Profile, type SplineKind } from 'pathlab-math';
import type { Spline } from 'pathlab-math/spline';
import { durationFor } from 'pathlab-math/motion';
const kind: SplineKind = 'b-spline';
const spline: Spline = createSpline([{ x: 0, y: 0 }, { x: 10, y: 5 }, { x: 20, y: 0 }], { kind, closed: false });
const p: ArcPoint = parameterize(spline, { method: 'gauss' }).at(3);
const profile: Profile = { kind: 'sine-pieces', k1: 0.2, k2: 0.8 };
export const out: number = p.x + distanceFraction(profile, 0.5) + durationFor(100, 50);
// @ts-expect-error: not a curve kind
export const wrong: SplineKind = 'spiral';
`;

function expected() {
  const { createSpline, parameterize } = spline;
  const { distanceFraction, PROFILE_KINDS } = motion;
  const arc = parameterize(createSpline(POINTS, { kind: 'cardinal', tension: 0.5 }));
  const half = arc.at(arc.length / 2);
  return {
    length: arc.length,
    half: [half.x, half.y, half.angle, half.segment, half.u],
    profiles: PROFILE_KINDS.filter((k) => k !== 'sine-pieces' && k !== 'parabolic').map((kind) =>
      distanceFraction({ kind }, 0.3),
    ),
  };
}

function tsc(cwd: string): string {
  try {
    execFileSync(process.execPath, [resolve('node_modules/typescript/bin/tsc'), '-p', 'tsconfig.json'], {
      cwd,
      encoding: 'utf8',
    });
    return '';
  } catch (error) {
    return String((error as { stdout?: string }).stdout ?? error);
  }
}

beforeAll(async () => {
  work = mkdtempSync(join(tmpdir(), 'pathlab-math-'));
  // The package folder as committed (package.json, README), built here so that the worktree's dist stays as it is.
  const pkg = join(work, 'package');
  mkdirSync(pkg);
  for (const f of ['package.json', 'README.md']) copyFileSync(join(PACKAGE_DIR, f), join(pkg, f));
  await buildLib(pkg);
  execFileSync(npm, ['pack', '--silent', '--pack-destination', work], { cwd: pkg, encoding: 'utf8' });
  const tarball = readdirSync(work).find((f) => f.endsWith('.tgz'));
  if (!tarball) throw new Error(`npm pack left no tarball in ${work}`);
  project = join(work, 'consumer');
  mkdirSync(project);
  writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'consumer', private: true, type: 'module' }));
  execFileSync(npm, ['install', '--offline', '--no-audit', '--no-fund', '--ignore-scripts', join(work, tarball)], {
    cwd: project,
    encoding: 'utf8',
  });
  writeFileSync(join(project, 'use.mjs'), USE);
}, 180_000);

afterAll(() => {
  if (work) rmSync(work, { recursive: true, force: true });
});

describe('the pathlab-math package', () => {
  it('installs with no dependencies', () => {
    const lock = JSON.parse(readFileSync(join(project, 'package-lock.json'), 'utf8')) as {
      packages: Record<string, unknown>;
    };
    expect(Object.keys(lock.packages).sort()).toEqual(['', 'node_modules/pathlab-math']);
  });

  it('computes from Node what the source computes: a spline, its arc length, at(s), the profiles', () => {
    const got = JSON.parse(execFileSync(process.execPath, ['use.mjs'], { cwd: project, encoding: 'utf8' })) as {
      length: number;
      half: number[];
      line: number[];
      profiles: number[];
      playback: string;
      exports: { root: string[]; spline: string[]; motion: string[] };
    };
    const want = expected();
    expectClose(got.length, want.length, undefined, 'length');
    got.half.forEach((v, i) => {
      expectClose(v, want.half[i]!, undefined, `at(length / 2)[${i}]`);
    });
    expect(got.profiles).toHaveLength(want.profiles.length);
    got.profiles.forEach((v, i) => {
      expectClose(v, want.profiles[i]!, undefined, `profile ${i}`);
    });
    // A straight Bézier with evenly spaced control points moves at constant speed: exact values.
    expectClose(got.line[0]!, 300, 1e-9, 'line length');
    expectClose(got.line[1]!, 150, 1e-9, 'line at(150).x');
    expectClose(got.line[2]!, 0, 1e-9, 'line at(150).y');
    expect(got.playback).toBe('function');
  });

  it('exports exactly what src/spline/index.ts and src/motion/index.ts export', () => {
    const got = JSON.parse(execFileSync(process.execPath, ['use.mjs'], { cwd: project, encoding: 'utf8' })) as {
      exports: { root: string[]; spline: string[]; motion: string[] };
    };
    expect(got.exports.spline).toEqual(Object.keys(spline).sort());
    expect(got.exports.motion).toEqual(Object.keys(motion).sort());
    expect(got.exports.root).toEqual([...Object.keys(spline), ...Object.keys(motion)].sort());
  });

  it('type-checks a consumer under Node ESM resolution, and rejects a wrong type', { timeout: 120_000 }, () => {
    writeFileSync(
      join(project, 'tsconfig.json'),
      JSON.stringify({
        compilerOptions: {
          module: 'nodenext',
          moduleResolution: 'nodenext',
          target: 'es2022',
          strict: true,
          noEmit: true,
          types: [],
        },
        files: ['check.ts'],
      }),
    );
    writeFileSync(join(project, 'check.ts'), CHECK);
    expect(tsc(project)).toBe('');
    writeFileSync(
      join(project, 'check.ts'),
      CHECK.replace("const kind: SplineKind = 'b-spline'", "const kind: SplineKind = 'spiral'"),
    );
    expect(tsc(project)).toMatch(/error TS2322.*'"spiral"'/);
  });
});
