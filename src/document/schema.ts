/**
 * @file The saved form of a Pathlab document (JSON), version 2:
 *
 * ```json
 * {
 *   "format": "pathlab",
 *   "version": 2,
 *   "points": [[120, 80], [200.5, 140, { "tension": 0.5, "bias": -0.25 }]],
 *   "settings": { "kind": "cardinal", "tension": 0.5, "ends": "reflect", "closed": false,
 *                 "grain": 16, "density": 4, "showPolygon": true, "showMarkers": true,
 *                 "showCurve": true, "arcLength": true, "arcMethod": "gauss", "speed": 200,
 *                 "profile": { "kind": "uniform" }, "loop": "loop", "sprite": "car",
 *                 "alpha": 0.5, "kbTension": 0, "kbContinuity": 0, "kbBias": 0,
 *                 "spriteAnchor": "path", "headingConvention": "math" }
 * }
 * ```
 *
 * - `format` must be `"pathlab"` and `version` must be `2` or `1`: anything else (a later version
 *   included) is refused with a message naming it, never guessed at.
 * - Version 1 (files, autosaves and share links written before version 2) is migrated on reading: it is
 *   read by its own rules — the kinds cardinal, blended-parabola, b-spline and bezier, `[x, y]` points — and
 *   the settings version 2 added (`alpha`, `kbTension`, `kbContinuity`, `kbBias`) take their defaults, so it
 *   opens exactly as before.
 * - `points`: at most `LIMITS.points.max` control points in world px, each `[x, y]`, `[x, y, tcb]` or
 *   `{ "x": x, "y": y, "tcb": tcb }` (serialize writes the arrays); every coordinate a finite number with
 *   |v| ≤ `COORDINATE_LIMIT`. `tcb` is the point's Kochanek–Bartels override, `{ "tension", "continuity",
 *   "bias" }`, each optional and in [−1, 1].
 * - `settings`: optional, and so is each setting in it: a missing one takes its default from
 *   DEFAULT_SETTINGS (older files stay readable when a setting is added). A present setting of the wrong
 *   type or out of its range (LIMITS) is refused with a message naming it — never silently clamped.
 *   `profile` is `{ "kind": ... }`, plus `k1 ≤ k2` in [0, 1] for `"sine-pieces"` and `t1 ≤ t2` in [0, 1]
 *   for `"parabolic"` (both required for those kinds).
 * - Unknown keys (at the top level, in `settings`, in `profile`, in a `{x, y}` point) are ignored and
 *   dropped: they cannot carry code or reach the page, and a file from a tool that adds a `"name"` still
 *   opens.
 * - Text input is limited to `MAX_DOCUMENT_BYTES` (UTF-8).
 */
import type { Profile } from '../motion/types';
import { DEFAULT_SETTINGS, type ControlPoint, type PathDocument, type PointTcb, type Settings } from './types';
import { FORMAT, VERSION, validateDocument, type ParseResult } from './validate';

export { COORDINATE_LIMIT, FORMAT, READ_VERSIONS, VERSION, validateDocument, type ParseResult } from './validate';

/** Largest document text accepted (files, pasted text, share links after decompression), bytes. */
export const MAX_DOCUMENT_BYTES = 10 * 1024 * 1024;

/** The JSON value that {@link serialize} writes, as plain data. */
export interface SerializedDocument {
  format: typeof FORMAT;
  version: typeof VERSION;
  points: ([number, number] | [number, number, PointTcb])[];
  settings: Record<string, unknown>;
}

/** Only the profile's own parameters, in a fixed order (no stray keys carried along). */
function profileData(p: Profile): Profile {
  switch (p.kind) {
    case 'sine-pieces':
      return { kind: p.kind, k1: p.k1, k2: p.k2 };
    case 'parabolic':
      return { kind: p.kind, t1: p.t1, t2: p.t2 };
    default:
      return { kind: p.kind };
  }
}

/** Only the override's own values, in a fixed order. */
function tcbData(t: PointTcb): PointTcb {
  const out: { tension?: number; continuity?: number; bias?: number } = {};
  if (t.tension !== undefined) out.tension = t.tension;
  if (t.continuity !== undefined) out.continuity = t.continuity;
  if (t.bias !== undefined) out.bias = t.bias;
  return out;
}

/** The document as the plain JSON value of the schema (keys in a fixed order). */
export function toSerialized(doc: PathDocument): SerializedDocument {
  const s: Settings = doc.settings;
  const settings: Record<string, unknown> = {};
  for (const key of Object.keys(DEFAULT_SETTINGS) as (keyof Settings)[]) {
    settings[key] = key === 'profile' ? profileData(s.profile) : s[key];
  }
  return {
    format: FORMAT,
    version: VERSION,
    points: doc.points.map((p: ControlPoint) => (p.tcb === undefined ? [p.x, p.y] : [p.x, p.y, tcbData(p.tcb)])),
    settings,
  };
}

/**
 * The document as schema-version-2 JSON text. `pretty` puts each point and setting on its own line
 * (for files people may read); the default is compact (autosave, share links). Numbers are written
 * exactly (JSON's shortest round-trip form), so parseDocument(serialize(doc)) equals doc.
 */
export function serialize(doc: PathDocument, options: { pretty?: boolean } = {}): string {
  const data = toSerialized(doc);
  if (!options.pretty) return JSON.stringify(data);
  const points = data.points.map((p) => `    ${JSON.stringify(p).replace(/,/g, ', ')}`).join(',\n');
  const settings = JSON.stringify(data.settings, null, 2).replace(/\n/g, '\n  ');
  return [
    '{',
    `  "format": ${JSON.stringify(FORMAT)},`,
    `  "version": ${VERSION},`,
    data.points.length ? `  "points": [\n${points}\n  ],` : '  "points": [],',
    `  "settings": ${settings}`,
    '}',
    '',
  ].join('\n');
}

/** UTF-8 length of a string, bytes, without allocating (lone surrogates count as 3, as TextEncoder writes U+FFFD). */
export function utf8Length(text: string): number {
  let n = 0;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (c < 0x80) n += 1;
    else if (c < 0x800) n += 2;
    else if (c >= 0xd800 && c <= 0xdbff && i + 1 < text.length) {
      const d = text.charCodeAt(i + 1);
      if (d >= 0xdc00 && d <= 0xdfff) {
        n += 4;
        i++;
      } else n += 3;
    } else n += 3;
  }
  return n;
}

/** "12.3 MB" for a byte count. */
export function formatBytes(bytes: number): string {
  if (bytes < 1024) return `${bytes} bytes`;
  if (bytes < 1024 * 1024) return `${(bytes / 1024).toFixed(1)} KB`;
  return `${(bytes / (1024 * 1024)).toFixed(1)} MB`;
}

/**
 * The size of an oversized input against the limit, in exact bytes so the two never read the same:
 * "10,485,770 bytes, over the 10 MB (10,485,760-byte) limit".
 */
export function overSizeLimit(bytes: number): string {
  const mb = MAX_DOCUMENT_BYTES / (1024 * 1024);
  return `${bytes.toLocaleString('en-US')} bytes, over the ${mb} MB (${MAX_DOCUMENT_BYTES.toLocaleString('en-US')}-byte) limit`;
}

/**
 * Reads a document. A string is JSON text (at most MAX_DOCUMENT_BYTES); anything else is taken as an
 * already-parsed JSON value. Never throws: on any problem it returns `{ ok: false, error }` with a message
 * naming what is wrong and where (e.g. "points[17].x is not a finite number").
 */
export function parseDocument(input: unknown): ParseResult {
  try {
    if (typeof input !== 'string') return validateDocument(input);
    const bytes = utf8Length(input);
    if (bytes > MAX_DOCUMENT_BYTES) {
      return {
        ok: false,
        error: `The document is ${overSizeLimit(bytes)}.`,
      };
    }
    if (input.trim() === '') return { ok: false, error: 'The document is empty: expected Pathlab JSON.' };
    let value: unknown;
    try {
      value = JSON.parse(input);
    } catch (e) {
      return { ok: false, error: `Not JSON: ${e instanceof Error ? e.message : String(e)}.` };
    }
    return validateDocument(value);
  } catch (e) {
    // Defensive: validateDocument reads only own data properties, but a hostile object input
    // (a Proxy, a throwing getter) must still not escape as an exception.
    return { ok: false, error: `The document could not be read: ${e instanceof Error ? e.message : String(e)}.` };
  }
}
