import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { restoreSaved } from '../../src/document/restoreSaved';
import { parseDocument, serialize, VERSION } from '../../src/document/schema';
import { decodeShareHash } from '../../src/document/share';
import { DEFAULT_SETTINGS, type PathDocument } from '../../src/document/types';

// Fixtures written as version 1 wrote them: a pretty file, a compact autosave value, a deflate-raw share link.
const fixture = (name: string): string => readFileSync(new URL(`./fixtures/${name}`, import.meta.url), 'utf8');

function docOf(input: unknown): PathDocument {
  const r = parseDocument(input);
  if (!r.ok) throw new Error(`expected a document, got: ${r.error}`);
  return r.doc;
}

function errorOf(input: unknown): string {
  const r = parseDocument(input);
  if (r.ok) throw new Error('expected a rejection');
  return r.error;
}

/** The settings version 2 added, at their defaults: what every version-1 document migrates to. */
const ADDED = {
  alpha: DEFAULT_SETTINGS.alpha,
  kbTension: DEFAULT_SETTINGS.kbTension,
  kbContinuity: DEFAULT_SETTINGS.kbContinuity,
  kbBias: DEFAULT_SETTINGS.kbBias,
  spriteAnchor: DEFAULT_SETTINGS.spriteAnchor,
  headingConvention: DEFAULT_SETTINGS.headingConvention,
};

describe('version 1 documents open exactly as before', () => {
  it('a version-1 file: its points and every setting, the added settings at their defaults', () => {
    const doc = docOf(fixture('v1-file.pathlab.json'));
    expect(doc).toEqual({
      points: [
        { x: 120, y: 80 },
        { x: 200.5, y: 140 },
        { x: 320, y: 60.25 },
        { x: 410, y: 210 },
      ],
      settings: {
        kind: 'blended-parabola',
        tension: 0.75,
        ends: 'duplicate',
        closed: false,
        grain: 24,
        density: 3,
        showPolygon: false,
        showMarkers: true,
        showCurve: true,
        arcLength: true,
        arcMethod: 'simpson',
        speed: 350,
        profile: { kind: 'sine-pieces', k1: 0.2, k2: 0.8 },
        loop: 'ping-pong',
        sprite: 'walker',
        ...ADDED,
      },
    });
    // Saved again it is version 2 and reads back the same.
    const saved = serialize(doc);
    expect((JSON.parse(saved) as { version: number }).version).toBe(VERSION);
    expect(VERSION).toBe(2);
    expect(docOf(saved)).toEqual(doc);
  });

  it('a version-1 autosave restores', () => {
    const text = fixture('v1-autosave.txt');
    const restored = restoreSaved(() => ({
      getItem: () => text,
      setItem: () => undefined,
      removeItem: () => undefined,
    }));
    expect(restored.kind).toBe('restored');
    if (restored.kind !== 'restored') return;
    expect(restored.doc.points).toEqual([
      { x: 5, y: 5 },
      { x: 50, y: 90 },
      { x: 140, y: 20 },
      { x: 260, y: 200 },
    ]);
    expect(restored.doc.settings).toEqual({ ...DEFAULT_SETTINGS, kind: 'bezier', tension: 1.25 });
  });

  it('a version-1 share link opens', async () => {
    const url = fixture('v1-share-link.txt').trim();
    const result = await decodeShareHash(url.slice(url.indexOf('#')));
    expect(result).not.toBeNull();
    if (result === null || !result.ok) throw new Error(`expected a document, got ${JSON.stringify(result)}`);
    expect(result.doc).toEqual({
      points: [
        { x: 10, y: 20 },
        { x: 300, y: 40 },
        { x: 220, y: 310 },
      ],
      settings: { ...DEFAULT_SETTINGS, tension: 1.25, closed: true },
    });
  });

  it('version 1 keeps its own rules: its four kinds, [x, y] points, and no version-2 settings', () => {
    const v1 = JSON.parse(fixture('v1-file.pathlab.json')) as Record<string, unknown>;
    const settings = v1.settings as Record<string, unknown>;
    expect(errorOf({ ...v1, settings: { ...settings, kind: 'natural' } })).toMatch(/settings\.kind must be one of/);
    expect(errorOf({ ...v1, points: [[1, 2, { bias: 0.5 }]] })).toMatch(/points\[0\] must be \[x, y\]/);
    // Version 1 ignored keys it did not know; a key that later became a setting is still ignored there.
    expect(
      docOf({
        ...v1,
        settings: { ...settings, alpha: 'x', kbBias: 7, spriteAnchor: 'centre', headingConvention: 'screen' },
      }).settings,
    ).toMatchObject(ADDED);
  });
});

describe('version 2', () => {
  it('saves the new settings and the per-point overrides, and reads them back', () => {
    const doc: PathDocument = {
      points: [
        { x: 0, y: 0 },
        { x: 100, y: 50, tcb: { tension: 0.5, bias: -0.25 } },
        { x: 200, y: 0, tcb: { continuity: -1 } },
        { x: 300, y: 80 },
      ],
      settings: {
        ...DEFAULT_SETTINGS,
        kind: 'kochanek-bartels',
        alpha: 1,
        kbTension: 0.2,
        kbContinuity: -0.4,
        kbBias: 1,
      },
    };
    const data = JSON.parse(serialize(doc)) as { points: unknown[]; settings: Record<string, unknown> };
    expect(data.points[1]).toEqual([100, 50, { tension: 0.5, bias: -0.25 }]);
    expect(data.points[0]).toEqual([0, 0]);
    expect(data.settings).toMatchObject({ alpha: 1, kbTension: 0.2, kbContinuity: -0.4, kbBias: 1 });
    expect(docOf(serialize(doc))).toEqual(doc);
    expect(docOf(serialize(doc, { pretty: true }))).toEqual(doc);
  });

  it('refuses an override out of [−1, 1] or of the wrong type, naming it', () => {
    const base = { format: 'pathlab', version: 2 };
    expect(errorOf({ ...base, points: [[0, 0, { bias: 2 }]] })).toMatch(/points\[0\]\[2\]\.bias/);
    expect(errorOf({ ...base, points: [{ x: 0, y: 0, tcb: { tension: 'hard' } }] })).toMatch(
      /points\[0\]\.tcb\.tension/,
    );
    expect(errorOf({ ...base, points: [], settings: { alpha: 1.5 } })).toMatch(/settings\.alpha/);
    expect(errorOf({ ...base, points: [], settings: { kbContinuity: -3 } })).toMatch(/settings\.kbContinuity/);
  });

  it('an empty override is no override', () => {
    expect(docOf({ format: 'pathlab', version: 2, points: [[1, 2, {}]] }).points).toEqual([{ x: 1, y: 2 }]);
  });

  it('a version-3 file is refused with a message naming its version', () => {
    const v3 = { ...(JSON.parse(fixture('v1-file.pathlab.json')) as object), version: 3 };
    expect(errorOf(v3)).toBe('Unsupported version 3: this Pathlab reads versions 1 and 2.');
    expect(errorOf(JSON.stringify(v3))).toMatch(/version 3/);
  });
});
