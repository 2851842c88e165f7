// Seeded fuzz of the schema validator: random JSON, valid documents and mutated valid documents,
// checked against an independent, deliberately plain re-statement of the schema (the oracle).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { parseDocument, serialize, toSerialized } from '../../src/document/schema';
import {
  DEFAULT_SETTINGS,
  HEADING_CONVENTIONS,
  SPRITE_ANCHORS,
  SPRITE_KINDS,
  type PathDocument,
} from '../../src/document/types';
import { LOOP_MODES, PROFILE_KINDS } from '../../src/motion/types';
import { ARC_METHODS } from '../../src/spline/parameterize';
import { ENDS, SPLINE_KINDS } from '../../src/spline/types';
import { SEED, documentArb } from './arbitraries';

const has = (o: object, k: string): boolean => Object.prototype.hasOwnProperty.call(o, k);
const isObj = (v: unknown): v is Record<string, unknown> => typeof v === 'object' && v !== null && !Array.isArray(v);
const num = (v: unknown, lo: number, hi: number): boolean =>
  typeof v === 'number' && Number.isFinite(v) && v >= lo && v <= hi;
const int = (v: unknown, lo: number, hi: number): boolean => num(v, lo, hi) && Number.isInteger(v);
const bool = (v: unknown): boolean => typeof v === 'boolean';
const among =
  (allowed: readonly string[]) =>
  (v: unknown): boolean =>
    typeof v === 'string' && allowed.includes(v);

function profileOk(p: unknown): boolean {
  if (!isObj(p) || !has(p, 'kind')) return false;
  const k = p.kind;
  if (k === 'sine-pieces') return num(p.k1, 0, 1) && num(p.k2, 0, 1) && (p.k1 as number) <= (p.k2 as number);
  if (k === 'parabolic') return num(p.t1, 0, 1) && num(p.t2, 0, 1) && (p.t1 as number) <= (p.t2 as number);
  return among(PROFILE_KINDS.filter((kind) => kind !== 'sine-pieces' && kind !== 'parabolic'))(k);
}

const SETTING_CHECKS: Record<string, (v: unknown) => boolean> = {
  kind: among(SPLINE_KINDS),
  tension: (v) => num(v, 0, 2),
  ends: among(ENDS),
  closed: bool,
  grain: (v) => int(v, 1, 256),
  density: (v) => int(v, 0, 64),
  showPolygon: bool,
  showMarkers: bool,
  showCurve: bool,
  arcLength: bool,
  arcMethod: among(ARC_METHODS),
  speed: (v) => num(v, 1, 5000),
  profile: profileOk,
  loop: among(LOOP_MODES),
  sprite: among(SPRITE_KINDS),
  spriteAnchor: among(SPRITE_ANCHORS),
  alpha: (v) => num(v, 0, 1),
  kbTension: (v) => num(v, -1, 1),
  kbContinuity: (v) => num(v, -1, 1),
  kbBias: (v) => num(v, -1, 1),
  headingConvention: among(HEADING_CONVENTIONS),
};

const coordOk = (v: unknown): boolean => num(v, -1e9, 1e9);

/** The settings version 2 added: a version-1 file's keys of these names are ignored. */
const V2_ONLY = ['alpha', 'kbTension', 'kbContinuity', 'kbBias'];
/** The kinds version 1 knew. */
const V1_KINDS = ['cardinal', 'blended-parabola', 'b-spline', 'bezier'];

/** A point's overrides (version 2): an object whose tension, continuity, bias, where present, are in [−1, 1]. */
const tcbOk = (t: unknown): boolean =>
  isObj(t) && ['tension', 'continuity', 'bias'].every((k) => !has(t, k) || num(t[k], -1, 1));

/** The oracle: does this JSON value satisfy the schema (version 2, or version 1 by its own rules)? */
function oracleAccepts(v: unknown): boolean {
  if (!isObj(v) || !has(v, 'format') || !has(v, 'version') || v.format !== 'pathlab') return false;
  if (v.version !== 1 && v.version !== 2) return false;
  const v2 = v.version === 2;
  if (!has(v, 'points') || !Array.isArray(v.points) || v.points.length > 100_000) return false;
  for (const p of v.points as unknown[]) {
    if (Array.isArray(p)) {
      if (!(p.length === 2 || (v2 && p.length === 3)) || !coordOk(p[0]) || !coordOk(p[1])) return false;
      if (p.length === 3 && !tcbOk(p[2])) return false;
    } else if (isObj(p)) {
      if (!has(p, 'x') || !has(p, 'y') || !coordOk(p.x) || !coordOk(p.y)) return false;
      if (v2 && has(p, 'tcb') && !tcbOk(p.tcb)) return false;
    } else return false;
  }
  if (!has(v, 'settings')) return true;
  const s = v.settings;
  if (!isObj(s)) return false;
  return Object.entries(SETTING_CHECKS).every(
    ([k, ok]) => !has(s, k) || (!v2 && V2_ONLY.includes(k)) || (k === 'kind' && !v2 ? among(V1_KINDS)(s[k]) : ok(s[k])),
  );
}

/** The overrides the oracle expects from an accepted point's tcb value (none when it gives no value). */
function oracleTcb(t: unknown): Record<string, number> | undefined {
  if (!isObj(t)) return undefined;
  const out: Record<string, number> = {};
  for (const k of ['tension', 'continuity', 'bias']) if (has(t, k)) out[k] = (t[k] as number) + 0;
  return Object.keys(out).length > 0 ? out : undefined;
}

/** The document the oracle expects from an accepted value. */
function oracleDocument(v: Record<string, unknown>): PathDocument {
  const v2 = v.version === 2;
  const points = (v.points as unknown[]).map((p) => {
    const point = Array.isArray(p)
      ? { x: (p[0] as number) + 0, y: (p[1] as number) + 0 }
      : { x: (p as { x: number }).x + 0, y: (p as { y: number }).y + 0 };
    const raw: unknown = !v2 ? undefined : Array.isArray(p) ? p[2] : (p as Record<string, unknown>).tcb;
    const tcb = oracleTcb(raw);
    return tcb === undefined ? point : { ...point, tcb };
  });
  const s = (v.settings ?? {}) as Record<string, unknown>;
  const settings: Record<string, unknown> = {};
  for (const k of Object.keys(DEFAULT_SETTINGS)) {
    const read = has(s, k) && (v2 || !V2_ONLY.includes(k));
    let value = read ? s[k] : DEFAULT_SETTINGS[k as keyof typeof DEFAULT_SETTINGS];
    if (typeof value === 'number') value += 0;
    if (k === 'profile') {
      const p = value as Record<string, number | string>;
      value =
        p.kind === 'sine-pieces'
          ? { kind: p.kind, k1: (p.k1 as number) + 0, k2: (p.k2 as number) + 0 }
          : p.kind === 'parabolic'
            ? { kind: p.kind, t1: (p.t1 as number) + 0, t2: (p.t2 as number) + 0 }
            : { kind: p.kind };
    }
    settings[k] = value;
  }
  return { points, settings } as unknown as PathDocument;
}

/** Checks parseDocument against the oracle on a value and on its JSON text. */
function agreesWithOracle(value: unknown): void {
  const expected = oracleAccepts(value);
  const fromValue = parseDocument(value);
  expect(fromValue.ok).toBe(expected);
  if (fromValue.ok) expect(fromValue.doc).toEqual(oracleDocument(value as Record<string, unknown>));
  else expect(fromValue.error.length).toBeGreaterThan(0);
  // undefined for a value JSON cannot hold (undefined itself, a function).
  const text = JSON.stringify(value) as string | undefined;
  if (text === undefined) return;
  // JSON text loses -0 and non-finite numbers (they become 0 / null), so the text gets its own verdict.
  const reparsed: unknown = JSON.parse(text);
  const fromText = parseDocument(text);
  expect(fromText.ok).toBe(oracleAccepts(reparsed));
}

const SETTING_KEYS = [...Object.keys(DEFAULT_SETTINGS), 'k1', 'k2', 't1', 't2', 'kind'];

/** A mutation of a valid document's JSON value: replace, delete or add something somewhere. */
const mutationArb = fc.record({
  target: fc.constantFrom('top', 'points', 'point', 'settings', 'profile'),
  op: fc.constantFrom('set', 'delete'),
  key: fc.oneof(
    fc.constantFrom('format', 'version', 'points', 'settings', 'x', 'y', 'tcb', '0', '1', '2', ...SETTING_KEYS),
    fc.string({ maxLength: 4 }),
  ),
  index: fc.nat(60),
  value: fc.oneof(
    fc.jsonValue({ maxDepth: 2 }),
    fc.double(),
    fc.integer({ min: -10, max: 300 }),
    fc.constantFrom(NaN, Infinity, -Infinity, -0, 1e9, 1e10, 'pathlab', 1, 2, 0.5, true, false, null),
  ),
});

type Mutation = { target: string; op: string; key: string; index: number; value: unknown };

const isContainer = (v: unknown): v is Record<string, unknown> | unknown[] => typeof v === 'object' && v !== null;

/** Applies one mutation to a copy; where an earlier mutation removed the target, the root is mutated. */
function mutate(base: unknown, m: Mutation): unknown {
  if (!isContainer(base)) return base;
  const root = structuredClone(base) as Record<string, unknown>;
  const points = Array.isArray(root.points) ? (root.points as unknown[]) : [];
  const settings = isContainer(root.settings) ? (root.settings as Record<string, unknown>) : root;
  let into: unknown;
  switch (m.target) {
    case 'points':
      into = points;
      break;
    case 'point':
      into = points[m.index % Math.max(1, points.length)];
      break;
    case 'settings':
      into = settings;
      break;
    case 'profile':
      into = settings.profile;
      break;
    default:
      into = root;
  }
  const target = isContainer(into) ? into : root;
  const key = m.target === 'points' ? String(m.index % (points.length + 1)) : m.key;
  if (m.op === 'delete') {
    if (Array.isArray(target)) target.splice(Number(key) || 0, 1);
    else Reflect.deleteProperty(target, key);
  } else (target as Record<string, unknown>)[key] = m.value;
  return root;
}

/** A generous ceiling, not a speed claim: the machine is shared and the runs are many. */
const FUZZ_TIMEOUT_MS = 120_000;

describe('schema fuzz (seeded)', () => {
  it(
    'random JSON values: never throws, agrees with the oracle (10,000 runs)',
    () => {
      fc.assert(
        fc.property(fc.jsonValue(), (v) => {
          agreesWithOracle(v);
        }),
        { seed: SEED, numRuns: 10_000 },
      );
    },
    FUZZ_TIMEOUT_MS,
  );

  it(
    'random objects shaped almost like documents: agrees with the oracle (5,000 runs)',
    () => {
      const near = fc.record(
        {
          format: fc.constantFrom('pathlab', 'Pathlab', 1),
          version: fc.constantFrom(1, 2, 3, '1', 1.0),
          points: fc.array(fc.oneof(fc.tuple(fc.double(), fc.double()), fc.jsonValue({ maxDepth: 1 })), {
            maxLength: 8,
          }),
          settings: fc.dictionary(fc.constantFrom(...SETTING_KEYS), fc.jsonValue({ maxDepth: 1 })),
        },
        { requiredKeys: [] },
      );
      fc.assert(fc.property(near, agreesWithOracle), { seed: SEED, numRuns: 5_000 });
    },
    FUZZ_TIMEOUT_MS,
  );

  it(
    'valid documents are always accepted and round-trip exactly (2,000 runs)',
    () => {
      fc.assert(
        fc.property(documentArb(), (doc) => {
          const back = parseDocument(serialize(doc));
          expect(back).toEqual({ ok: true, doc });
          expect(parseDocument(serialize(doc, { pretty: true }))).toEqual({ ok: true, doc });
          expect(parseDocument(toSerialized(doc))).toEqual({ ok: true, doc });
        }),
        { seed: SEED, numRuns: 2_000 },
      );
    },
    FUZZ_TIMEOUT_MS,
  );

  it(
    'mutated valid documents: accepted exactly when still valid (10,000 runs)',
    () => {
      fc.assert(
        fc.property(documentArb(12), fc.array(mutationArb, { minLength: 1, maxLength: 3 }), (doc, mutations) => {
          let value: unknown = toSerialized(doc);
          for (const m of mutations) value = mutate(value, m);
          agreesWithOracle(value);
        }),
        { seed: SEED, numRuns: 10_000 },
      );
    },
    FUZZ_TIMEOUT_MS,
  );
});
