import { ENDS, SPLINE_KINDS as KINDS, type Point } from '../spline/types';
import { ARC_METHODS } from '../spline/parameterize';
import { LOOP_MODES as LOOPS, PROFILE_KINDS, type Profile } from '../motion/types';
import { checkNumber, type NumberRange } from './checkNumber';
import {
  DEFAULT_SETTINGS,
  HEADING_CONVENTIONS,
  LIMITS,
  SPRITE_KINDS as SPRITES,
  type PathDocument,
  type Settings,
} from './types';

/** The value of the `format` key of every Pathlab document. */
export const FORMAT = 'pathlab';

/** The schema version this build writes and the only one it reads. */
export const VERSION = 1;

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

function points(v: unknown): Point[] {
  if (v === undefined) fail('points is missing: expected an array of [x, y] pairs.');
  if (!Array.isArray(v)) fail(`points must be an array of [x, y] pairs (got ${describe(v)}).`);
  if (v.length > LIMITS.points.max) {
    fail(`points has ${v.length} points; the limit is ${LIMITS.points.max}.`);
  }
  const out: Point[] = new Array<Point>(v.length);
  for (let i = 0; i < v.length; i++) {
    const p: unknown = v[i];
    const where = `points[${i}]`;
    if (Array.isArray(p)) {
      if (p.length !== 2) fail(`${where} must be [x, y] (got an array of ${p.length}).`);
      out[i] = { x: coordinate(p[0], `${where}.x`), y: coordinate(p[1], `${where}.y`) };
    } else if (isObject(p)) {
      out[i] = { x: coordinate(own(p, 'x'), `${where}.x`), y: coordinate(own(p, 'y'), `${where}.y`) };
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

function settings(v: unknown): Settings {
  if (v === undefined) return DEFAULT_SETTINGS;
  if (!isObject(v)) fail(`settings must be an object (got ${describe(v)}).`);
  // A missing setting takes its default; a present one must be right.
  const get = <T>(key: keyof Settings, read: (x: unknown, where: string) => T): T => {
    const x = own(v, key);
    return x === undefined ? (DEFAULT_SETTINGS[key] as T) : read(x, `settings.${key}`);
  };
  return {
    kind: get('kind', (x, w) => oneOf(x, w, KINDS)),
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
    if (version !== VERSION) {
      return {
        ok: false,
        error:
          version === undefined
            ? `version is missing (expected ${VERSION}).`
            : typeof version === 'number'
              ? `Unsupported version ${version}: this Pathlab reads version ${VERSION}.`
              : `version must be the number ${VERSION} (got ${describe(version)}).`,
      };
    }
    return { ok: true, doc: { points: points(own(value, 'points')), settings: settings(own(value, 'settings')) } };
  } catch (e) {
    if (e instanceof SchemaError) return { ok: false, error: e.message };
    return { ok: false, error: `The document could not be read: ${e instanceof Error ? e.message : String(e)}.` };
  }
}
