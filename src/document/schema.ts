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
import { MAX_DOCUMENT_BYTES, overSizeLimit, utf8Length } from './serialize';
import { validateDocument, type ParseResult } from './validate';

export {
  FORMAT,
  MAX_DOCUMENT_BYTES,
  VERSION,
  formatBytes,
  overSizeLimit,
  serialize,
  toSerialized,
  utf8Length,
  type SerializedDocument,
} from './serialize';
export { COORDINATE_LIMIT, READ_VERSIONS, validateDocument, type ParseResult } from './validate';

/**
 * Reads a document. A string is JSON text (at most MAX_DOCUMENT_BYTES); anything else is taken as an
 * already-parsed JSON value. Never throws: on any problem it returns `{ ok: false, error }` with a message
 * naming what is wrong and where (e.g. "points[17].x is not a finite number").
 */
export function parseDocument(input: unknown): ParseResult {
  if (typeof input !== 'string') return readValue(input);
  const json = readJson(input);
  return json.ok ? readValue(json.value) : json;
}

/**
 * The first half of parseDocument for JSON text: its size, then JSON.parse. Apart, so that a large file's parse
 * and its validation (readValue) can be tasks of their own. Never throws.
 */
export function readJson(input: string): { ok: true; value: unknown } | { ok: false; error: string } {
  const bytes = utf8Length(input);
  if (bytes > MAX_DOCUMENT_BYTES) return { ok: false, error: `The document is ${overSizeLimit(bytes)}.` };
  if (input.trim() === '') return { ok: false, error: 'The document is empty: expected Pathlab JSON.' };
  try {
    return { ok: true, value: JSON.parse(input) };
  } catch (e) {
    return { ok: false, error: `Not JSON: ${e instanceof Error ? e.message : String(e)}.` };
  }
}

/** The second half of parseDocument: an already-parsed JSON value validated. Never throws. */
export function readValue(value: unknown): ParseResult {
  try {
    return validateDocument(value);
  } catch (e) {
    // Defensive: validateDocument reads only own data properties, but a hostile object input
    // (a Proxy, a throwing getter) must still not escape as an exception.
    return { ok: false, error: `The document could not be read: ${e instanceof Error ? e.message : String(e)}.` };
  }
}
