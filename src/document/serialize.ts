// Writing a document in its saved form (schema.ts describes the form) and the size limits of a document's
// text. Apart from the reader (schema.ts, with validate.ts), so that what autosave and the exports need is
// not tied to the validator, which the initial JavaScript leaves to a chunk of its own.
import type { Profile } from '../motion/types';
import { DEFAULT_SETTINGS, type ControlPoint, type PathDocument, type PointTcb, type Settings } from './types';

/** The value of the `format` key of every Pathlab document. */
export const FORMAT = 'pathlab';

/** The schema version this build writes. */
export const VERSION = 2;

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
  return {
    format: FORMAT,
    version: VERSION,
    points: doc.points.map(pointData),
    settings: settingsData(doc.settings),
  };
}

/** A point as the schema writes it: [x, y], or [x, y, tcb] with its own tension, continuity and bias. */
function pointData(p: ControlPoint): [number, number] | [number, number, PointTcb] {
  return p.tcb === undefined ? [p.x, p.y] : [p.x, p.y, tcbData(p.tcb)];
}

/** The settings as the schema writes them (keys in DEFAULT_SETTINGS order). */
function settingsData(s: Settings): Record<string, unknown> {
  const settings: Record<string, unknown> = {};
  for (const key of Object.keys(DEFAULT_SETTINGS) as (keyof Settings)[]) {
    settings[key] = key === 'profile' ? profileData(s.profile) : s[key];
  }
  return settings;
}

/**
 * The text `serialize(doc)` writes (compact), made `perStep` points at a time, yielding between: for a large
 * document, whose text takes tens of milliseconds to make, so that no one task holds the page that long.
 */
export function* serializeSteps(doc: PathDocument, perStep: number): Generator<void, string, void> {
  const { points } = doc;
  const parts: string[] = [];
  for (let from = 0; from < points.length; from += perStep) {
    if (from > 0) yield;
    // JSON.stringify of the slice's values, without its brackets: the pieces joined by commas are the array's.
    parts.push(JSON.stringify(points.slice(from, from + perStep).map(pointData)).slice(1, -1));
  }
  // The rest as toSerialized writes it, the points put in its empty array (the first `"points":[]`: only the
  // format and the version come before it).
  const shell = JSON.stringify(toSerialized({ ...doc, points: [] }));
  return shell.replace('"points":[]', () => `"points":[${parts.join(',')}]`);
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
