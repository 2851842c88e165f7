import { ENDS, SPLINE_KINDS as KINDS, type SplineKind } from '../spline/types';
import { ARC_METHODS } from '../spline/arcMethods';
import { LOOP_MODES as LOOPS, PROFILE_KINDS, type Profile } from '../motion/types';
import { checkNumber, type NumberRange } from './checkNumber';
import {
  DEFAULT_SETTINGS,
  LIMITS,
  SPRITE_ANCHORS,
  SPRITE_KINDS as SPRITES,
  type ControlPoint,
  type PathDocument,
  type PointTcb,
  HEADING_CONVENTIONS,
  type Settings,
} from './types';
import { FORMAT, VERSION } from './serialize';

/** The schema versions this build reads: version 1 files are migrated on reading (see schema.ts). */
export const READ_VERSIONS = [1, 2] as const;
type ReadVersion = (typeof READ_VERSIONS)[number];

/**
 * The curve kinds of version 1: a version-1 file naming a later kind was never written and is refused as it
 * always was.
 */
const V1_KINDS = ['cardinal', 'blended-parabola', 'b-spline', 'bezier'] as const satisfies readonly SplineKind[];

/** The settings version 2 added; a version-1 file's keys of these names are ignored, as unknown keys were. */
const V2_SETTINGS = [
  'alpha',
  'kbTension',
  'kbContinuity',
  'kbBias',
  'spriteAnchor',
  'headingConvention',
] as const satisfies readonly (keyof Settings)[];

/** Largest |coordinate| accepted, world px: beyond it the cubic coefficients lose all precision. */
export const COORDINATE_LIMIT = 1e9;

export type ParseResult = { ok: true; doc: PathDocument } | { ok: false; error: string };

/** Thrown inside the validator only; validateDocument turns it into `{ ok: false }`. */
class SchemaError extends Error {}

function fail(message: string): never {
  throw new SchemaError(message);
}

/** A short, safe description of a value for messages (never the whole value). */
function describe(v: unknown): string {
  if (v === undefined) return 'nothing';
  if (v === null) return 'null';
  if (Array.isArray(v)) return 'an array';
  switch (typeof v) {
    case 'string':
      return v.length > 24 ? `the text ${JSON.stringify(v.slice(0, 24))}…` : `the text ${JSON.stringify(v)}`;
    case 'number':
      return String(v);
    case 'boolean':
      return String(v);
    case 'object':
      return 'an object';
    default:
      return `a ${typeof v}`;
  }
}

type Obj = Record<string, unknown>;

function isObject(v: unknown): v is Obj {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

/** An own data property only: never a value from the prototype chain ("constructor", "__proto__"). */
function own(o: Obj, key: string): unknown {
  return Object.prototype.hasOwnProperty.call(o, key) ? o[key] : undefined;
}

function finite(v: unknown, where: string): number {
  if (typeof v !== 'number' || !Number.isFinite(v)) fail(`${where} is not a finite number (got ${describe(v)}).`);
  return v;
}

/** A finite number that checkNumber accepts for `range`; the message names the field by `where`. */
function ranged(v: unknown, where: string, range: NumberRange): number {
  const n = finite(v, where);
  const wrong = checkNumber(n, { label: where, ...range });
  if (wrong !== undefined) fail(wrong);
  return n + 0; // -0 → 0, so a saved document reads back identical
}

function oneOf<T extends string>(v: unknown, where: string, allowed: readonly T[]): T {
  if (typeof v !== 'string' || !(allowed as readonly string[]).includes(v)) {
    fail(`${where} must be one of ${allowed.map((a) => `"${a}"`).join(', ')} (got ${describe(v)}).`);
  }
  return v as T;
}

function bool(v: unknown, where: string): boolean {
  if (typeof v !== 'boolean') fail(`${where} must be true or false (got ${describe(v)}).`);
  return v;
}

function coordinate(v: unknown, where: string): number {
  const n = finite(v, where);
  if (Math.abs(n) > COORDINATE_LIMIT) fail(`${where} is out of range: |${n}| > ${COORDINATE_LIMIT}.`);
  return n + 0;
}

/** A point's Kochanek–Bartels overrides (version 2); an empty object is no override. */
function pointTcb(v: unknown, where: string): PointTcb | undefined {
  if (!isObject(v)) fail(`${where} must be an object like {"tension": 0.5} (got ${describe(v)}).`);
  const out: { tension?: number; continuity?: number; bias?: number } = {};
  for (const key of ['tension', 'continuity', 'bias'] as const) {
    const x = own(v, key);
    if (x !== undefined) out[key] = ranged(x, `${where}.${key}`, LIMITS.pointTcb);
  }
  return Object.keys(out).length > 0 ? out : undefined;
}

function point(x: number, y: number, tcb: PointTcb | undefined): ControlPoint {
  return tcb === undefined ? { x, y } : { x, y, tcb };
}

function points(v: unknown, version: ReadVersion): ControlPoint[] {
  if (v === undefined) fail('points is missing: expected an array of [x, y] pairs.');
  if (!Array.isArray(v)) fail(`points must be an array of [x, y] pairs (got ${describe(v)}).`);
  if (v.length > LIMITS.points.max) {
    fail(`points has ${v.length} points; the limit is ${LIMITS.points.max}.`);
  }
  const out: ControlPoint[] = new Array<ControlPoint>(v.length);
  for (let i = 0; i < v.length; i++) {
    const p: unknown = v[i];
    const where = `points[${i}]`;
    if (Array.isArray(p)) {
      // Version 2 adds an optional third element: the point's Kochanek–Bartels overrides.
      if (p.length !== 2 && !(version === 2 && p.length === 3)) {
        fail(
          version === 2
            ? `${where} must be [x, y] (got an array of ${p.length}); a third element may hold its overrides.`
            : `${where} must be [x, y] (got an array of ${p.length}).`,
        );
      }
      if (p.length === 3 && !isObject(p[2])) {
        fail(`${where} must be [x, y] or [x, y, {"tension": …}] (got ${describe(p[2])} as its third element).`);
      }
      const tcb = p.length === 3 ? pointTcb(p[2], `${where}[2]`) : undefined;
      out[i] = point(coordinate(p[0], `${where}.x`), coordinate(p[1], `${where}.y`), tcb);
    } else if (isObject(p)) {
      const t = version === 2 ? own(p, 'tcb') : undefined;
      const tcb = t === undefined ? undefined : pointTcb(t, `${where}.tcb`);
      out[i] = point(coordinate(own(p, 'x'), `${where}.x`), coordinate(own(p, 'y'), `${where}.y`), tcb);
    } else {
      fail(`${where} must be [x, y] or {"x": x, "y": y} (got ${describe(p)}).`);
    }
  }
  return out;
}

function profile(v: unknown): Profile {
  if (!isObject(v)) fail(`settings.profile must be an object like {"kind": "uniform"} (got ${describe(v)}).`);
  const kind = oneOf(own(v, 'kind'), 'settings.profile.kind', PROFILE_KINDS);
  const pair = (a: string, b: string): [number, number] => {
    const lo = ranged(own(v, a), `settings.profile.${a}`, LIMITS.profileFraction);
    const hi = ranged(own(v, b), `settings.profile.${b}`, LIMITS.profileFraction);
    if (lo > hi) fail(`settings.profile.${a} (${lo}) must not exceed settings.profile.${b} (${hi}).`);
    return [lo, hi];
  };
  if (kind === 'sine-pieces') {
    const [k1, k2] = pair('k1', 'k2');
    return { kind, k1, k2 };
  }
  if (kind === 'parabolic') {
    const [t1, t2] = pair('t1', 't2');
    return { kind, t1, t2 };
  }
  return { kind };
}

function settings(v: unknown, version: ReadVersion): Settings {
  if (v === undefined) return DEFAULT_SETTINGS;
  if (!isObject(v)) fail(`settings must be an object (got ${describe(v)}).`);
  const later: readonly string[] = version === 1 ? V2_SETTINGS : [];
  // A missing setting takes its default; a present one must be right.
  const get = <T>(key: keyof Settings, read: (x: unknown, where: string) => T): T => {
    const x = later.includes(key) ? undefined : own(v, key);
    return x === undefined ? (DEFAULT_SETTINGS[key] as T) : read(x, `settings.${key}`);
  };
  return {
    kind: get('kind', (x, w) => oneOf(x, w, version === 1 ? V1_KINDS : KINDS)),
    tension: get('tension', (x, w) => ranged(x, w, LIMITS.tension)),
    ends: get('ends', (x, w) => oneOf(x, w, ENDS)),
    closed: get('closed', bool),
    grain: get('grain', (x, w) => ranged(x, w, LIMITS.grain)),
    density: get('density', (x, w) => ranged(x, w, LIMITS.density)),
    showPolygon: get('showPolygon', bool),
    showMarkers: get('showMarkers', bool),
    showCurve: get('showCurve', bool),
    arcLength: get('arcLength', bool),
    arcMethod: get('arcMethod', (x, w) => oneOf(x, w, ARC_METHODS)),
    speed: get('speed', (x, w) => ranged(x, w, LIMITS.speed)),
    profile: get('profile', profile),
    loop: get('loop', (x, w) => oneOf(x, w, LOOPS)),
    sprite: get('sprite', (x, w) => oneOf(x, w, SPRITES)),
    spriteAnchor: get('spriteAnchor', (x, w) => oneOf(x, w, SPRITE_ANCHORS)),
    alpha: get('alpha', (x, w) => ranged(x, w, LIMITS.alpha)),
    kbTension: get('kbTension', (x, w) => ranged(x, w, LIMITS.kbTension)),
    kbContinuity: get('kbContinuity', (x, w) => ranged(x, w, LIMITS.kbContinuity)),
    kbBias: get('kbBias', (x, w) => ranged(x, w, LIMITS.kbBias)),
    headingConvention: get('headingConvention', (x, w) => oneOf(x, w, HEADING_CONVENTIONS)),
  };
}

/**
 * Checks an already-parsed JSON value against the schema (see schema.ts) and builds a fresh document
 * from it. Never throws; the error names the first problem found and where it is.
 */
export function validateDocument(value: unknown): ParseResult {
  try {
    if (!isObject(value)) {
      return { ok: false, error: `Not a Pathlab document: expected a JSON object (got ${describe(value)}).` };
    }
    const format = own(value, 'format');
    if (format !== FORMAT) {
      return {
        ok: false,
        error:
          format === undefined
            ? 'Not a Pathlab document: format is missing (expected "pathlab").'
            : `Not a Pathlab document: format must be "pathlab" (got ${describe(format)}).`,
      };
    }
    const version = own(value, 'version');
    if (version !== 1 && version !== 2) {
      return {
        ok: false,
        error:
          version === undefined
            ? `version is missing (expected ${VERSION}).`
            : typeof version === 'number'
              ? `Unsupported version ${version}: this Pathlab reads versions 1 and 2.`
              : `version must be the number 1 or 2 (got ${describe(version)}).`,
      };
    }
    // Version 1 migrates by reading it with its own rules: its four kinds, [x, y] points, and the
    // settings version 2 added left at their defaults.
    return {
      ok: true,
      doc: { points: points(own(value, 'points'), version), settings: settings(own(value, 'settings'), version) },
    };
  } catch (e) {
    if (e instanceof SchemaError) return { ok: false, error: e.message };
    return { ok: false, error: `The document could not be read: ${e instanceof Error ? e.message : String(e)}.` };
  }
}
