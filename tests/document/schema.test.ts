import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  FORMAT,
  MAX_DOCUMENT_BYTES,
  VERSION,
  parseDocument,
  readJson,
  readValue,
  serialize,
  toSerialized,
  utf8Length,
} from '../../src/document/schema';
import { DEFAULT_SETTINGS, EMPTY_DOCUMENT, LIMITS, type PathDocument } from '../../src/document/types';
import { serializeSteps } from '../../src/document/serialize';
import fc from 'fast-check';
import { documentArb, SEED } from './arbitraries';

/** A generous ceiling for the heavy tests, not a speed claim: the machine is shared. */
const SLOW_TEST_TIMEOUT_MS = 120_000;

const valid = (extra: Record<string, unknown> = {}): Record<string, unknown> => ({
  format: FORMAT,
  version: VERSION,
  points: [
    [10, 20],
    [30.5, -40],
  ],
  ...extra,
});

function errorOf(input: unknown): string {
  const r = parseDocument(input);
  if (r.ok) throw new Error(`expected a rejection, got a document with ${r.doc.points.length} points`);
  return r.error;
}

function docOf(input: unknown): PathDocument {
  const r = parseDocument(input);
  if (!r.ok) throw new Error(`expected a document, got: ${r.error}`);
  return r.doc;
}

describe('parseDocument rejects what is not a document', () => {
  it('rejects empty and blank text', () => {
    expect(errorOf('')).toMatch(/empty/);
    expect(errorOf('   \n')).toMatch(/empty/);
  });

  it('rejects text that is not JSON, saying so', () => {
    expect(errorOf('{"format": "pathlab",')).toMatch(/^Not JSON/);
    expect(errorOf('hello')).toMatch(/^Not JSON/);
    expect(errorOf('NaN')).toMatch(/^Not JSON/);
  });

  it('rejects JSON that is not an object', () => {
    // A string argument is always JSON text, so the value 'x' is the text '"x"'.
    for (const v of [null, 0, 'x', true, [], [valid()]]) {
      if (typeof v === 'string') {
        expect(errorOf(JSON.stringify(v))).toMatch(/expected a JSON object \(got the text "x"\)/);
        continue;
      }
      expect(errorOf(v)).toMatch(/expected a JSON object/);
      expect(errorOf(JSON.stringify(v))).toMatch(/expected a JSON object/);
    }
    expect(errorOf(undefined)).toMatch(/expected a JSON object/);
  });

  it('rejects a missing or wrong format', () => {
    expect(errorOf({ version: 1, points: [] })).toMatch(/format is missing/);
    expect(errorOf(valid({ format: 'svg' }))).toMatch(/format must be "pathlab" \(got the text "svg"\)/);
    expect(errorOf(valid({ format: 'PATHLAB' }))).toMatch(/format/);
  });

  it('rejects a missing, unknown or wrong-typed version', () => {
    expect(errorOf({ format: 'pathlab', points: [] })).toMatch(/version is missing/);
    expect(errorOf(valid({ version: 3 }))).toBe('Unsupported version 3: this Pathlab reads versions 1 and 2.');
    expect(errorOf(valid({ version: 0 }))).toMatch(/Unsupported version 0/);
    expect(errorOf(valid({ version: '1' }))).toMatch(/version must be the number 1/);
    expect(errorOf(valid({ version: 1.5 }))).toMatch(/Unsupported version 1.5/);
  });

  it('rejects missing or malformed points, naming the point', () => {
    expect(errorOf({ format: 'pathlab', version: 1 })).toMatch(/points is missing/);
    expect(errorOf(valid({ points: {} }))).toMatch(/points must be an array/);
    expect(errorOf(valid({ points: [[1, 2], [3]] }))).toMatch(/points\[1\] must be \[x, y\] \(got an array of 1\)/);
    expect(errorOf(valid({ points: [[1, 2, 3]] }))).toMatch(/points\[0\] must be \[x, y\]/);
    expect(errorOf(valid({ points: [[1, 2], 7] }))).toMatch(/points\[1\] must be \[x, y\] or/);
    expect(errorOf(valid({ points: [null] }))).toMatch(/points\[0\]/);
    expect(errorOf(valid({ points: [{ x: 1 }] }))).toMatch(/points\[0\]\.y is not a finite number/);
    // A missing value reads as missing, not as "a undefined".
    expect(errorOf(valid({ points: [{ x: 1 }] }))).toBe('points[0].y is not a finite number (got nothing).');
    expect(errorOf(valid({ settings: { profile: {} } }))).toMatch(
      /settings\.profile\.kind must be one of .* \(got nothing\)\.$/,
    );
    expect(errorOf(valid({ points: [[1, '2']] }))).toMatch(
      /points\[0\]\.y is not a finite number \(got the text "2"\)/,
    );
  });

  it('rejects non-finite coordinates, naming which one', () => {
    const pts: unknown[] = Array.from({ length: 20 }, (_, i) => [i, i]);
    pts[17] = [Number.NaN, 2];
    expect(errorOf(valid({ points: pts }))).toMatch(/^points\[17\]\.x is not a finite number/);
    expect(errorOf(valid({ points: [[1, Infinity]] }))).toMatch(/points\[0\]\.y is not a finite number/);
    // JSON has no Infinity, but a number too large for a double parses to it.
    expect(errorOf('{"format":"pathlab","version":1,"points":[[0,0],[1e999,0]]}')).toMatch(
      /^points\[1\]\.x is not a finite number \(got Infinity\)/,
    );
  });

  it('rejects coordinates beyond the coordinate limit', () => {
    expect(errorOf(valid({ points: [[1e10, 0]] }))).toMatch(/points\[0\]\.x is out of range/);
    expect(docOf(valid({ points: [[1e9, -1e9]] })).points).toEqual([{ x: 1e9, y: -1e9 }]);
  });

  it(
    'rejects more than the point limit and accepts exactly the limit',
    () => {
      const many = (n: number) => valid({ points: Array.from({ length: n }, (_, i) => [i, -i]) });
      expect(errorOf(many(LIMITS.points.max + 1))).toBe(
        `points has ${LIMITS.points.max + 1} points; the limit is 100000.`,
      );
      const doc = docOf(JSON.stringify(many(LIMITS.points.max)));
      expect(doc.points.length).toBe(LIMITS.points.max);
      expect(doc.points[99_999]).toEqual({ x: 99_999, y: -99_999 });
    },
    SLOW_TEST_TIMEOUT_MS,
  );

  it(
    'rejects text over the size limit before parsing it',
    () => {
      const text = JSON.stringify(valid({ padding: 'x'.repeat(MAX_DOCUMENT_BYTES) }));
      const size = new TextEncoder().encode(text).length.toLocaleString('en-US');
      expect(errorOf(text)).toBe(`The document is ${size} bytes, over the 10 MB (10,485,760-byte) limit.`);
      // Multi-byte text counts in UTF-8 bytes, not characters.
      const wide = JSON.stringify(valid({ padding: 'é'.repeat(MAX_DOCUMENT_BYTES / 2 + 1) }));
      expect(wide.length).toBeLessThan(MAX_DOCUMENT_BYTES);
      expect(errorOf(wide)).toMatch(/ bytes, over the 10 MB \(10,485,760-byte\) limit\.$/);
    },
    SLOW_TEST_TIMEOUT_MS,
  );

  it('rejects settings of the wrong type or out of range, naming the setting', () => {
    const s = (settings: unknown) => errorOf(valid({ settings }));
    expect(s([])).toMatch(/^settings must be an object/);
    expect(s('cardinal')).toMatch(/^settings must be an object/);
    expect(s({ kind: 'catmull' })).toMatch(
      /^settings\.kind must be one of "cardinal", "blended-parabola", "b-spline", "bezier"/,
    );
    expect(s({ tension: 2.5 })).toBe('settings.tension must be a number from 0 to 2 (got 2.5).');
    expect(s({ tension: -0.01 })).toMatch(/settings\.tension must be a number from 0 to 2/);
    expect(s({ tension: '0.5' })).toMatch(/settings\.tension is not a finite number/);
    expect(s({ ends: 'clamp' })).toMatch(/settings\.ends/);
    expect(s({ closed: 1 })).toBe('settings.closed must be true or false (got 1).');
    expect(s({ grain: 0 })).toMatch(/settings\.grain must be a whole number from 1 to 256/);
    expect(s({ grain: 257 })).toMatch(/settings\.grain/);
    expect(s({ grain: 16.5 })).toBe('settings.grain must be a whole number from 1 to 256 (got 16.5).');
    expect(s({ density: -1 })).toMatch(/settings\.density/);
    expect(s({ density: 65 })).toMatch(/settings\.density/);
    expect(s({ showPolygon: 'yes' })).toMatch(/settings\.showPolygon must be true or false/);
    expect(s({ showMarkers: null })).toMatch(/settings\.showMarkers/);
    expect(s({ showCurve: 0 })).toMatch(/settings\.showCurve/);
    expect(s({ arcLength: 'true' })).toMatch(/settings\.arcLength/);
    expect(s({ arcMethod: 'romberg' })).toMatch(/settings\.arcMethod/);
    expect(s({ speed: 0 })).toMatch(/settings\.speed must be a number from 1 to 5000 px\/s/);
    expect(s({ speed: 5001 })).toMatch(/settings\.speed/);
    expect(s({ loop: 'forever' })).toMatch(/settings\.loop/);
    expect(s({ sprite: 'plane' })).toMatch(/settings\.sprite/);
    expect(s({ spriteAnchor: 'top' })).toMatch(/settings\.spriteAnchor must be one of "path", "centre"/);
  });

  it('rejects malformed motion profiles', () => {
    const p = (profile: unknown) => errorOf(valid({ settings: { profile } }));
    expect(p('uniform')).toMatch(/settings\.profile must be an object/);
    expect(p({})).toMatch(/settings\.profile\.kind must be one of/);
    expect(p({ kind: 'bounce' })).toMatch(/settings\.profile\.kind/);
    expect(p({ kind: 'sine-pieces' })).toMatch(/settings\.profile\.k1 is not a finite number/);
    expect(p({ kind: 'sine-pieces', k1: 0.2 })).toMatch(/settings\.profile\.k2/);
    expect(p({ kind: 'sine-pieces', k1: 0.8, k2: 0.2 })).toBe(
      'settings.profile.k1 (0.8) must not exceed settings.profile.k2 (0.2).',
    );
    expect(p({ kind: 'parabolic', t1: -0.1, t2: 0.5 })).toMatch(/settings\.profile\.t1 must be a number from 0 to 1/);
    expect(p({ kind: 'parabolic', t1: 0.1, t2: 1.5 })).toMatch(/settings\.profile\.t2/);
  });

  it('never throws on hostile objects', () => {
    const throwing = new Proxy(
      {},
      {
        get() {
          throw new Error('boom');
        },
        has() {
          throw new Error('boom');
        },
        getOwnPropertyDescriptor() {
          throw new Error('boom');
        },
      },
    );
    expect(errorOf(throwing)).toMatch(/could not be read: boom/);
    const getter = {
      format: 'pathlab',
      version: 1,
      get points(): unknown {
        throw new Error('nope');
      },
    };
    expect(errorOf(getter)).toMatch(/nope/);
  });

  it('does not read keys from the prototype chain', () => {
    const proto = { format: 'pathlab', version: 1, points: [] };
    expect(errorOf(Object.create(proto))).toMatch(/format is missing/);
    expect(errorOf('{"__proto__": {"format": "pathlab", "version": 1, "points": []}}')).toMatch(/format is missing/);
  });
});

describe('parseDocument accepts documents', () => {
  it('reads the smallest document: no points, default settings', () => {
    expect(docOf({ format: 'pathlab', version: 1, points: [] })).toEqual(EMPTY_DOCUMENT);
    expect(docOf('{"format":"pathlab","version":1,"points":[]}')).toEqual(EMPTY_DOCUMENT);
  });

  it('reads points as [x, y] pairs or {x, y} objects, mixed', () => {
    expect(docOf(valid({ points: [[1, 2], { x: 3, y: 4, label: 'ignored' }] })).points).toEqual([
      { x: 1, y: 2 },
      { x: 3, y: 4 },
    ]);
  });

  it('fills each missing setting with its default and keeps the present ones', () => {
    const doc = docOf(valid({ settings: { kind: 'bezier', grain: 64 } }));
    expect(doc.settings).toEqual({ ...DEFAULT_SETTINGS, kind: 'bezier', grain: 64 });
  });

  it('ignores and drops unknown keys everywhere', () => {
    const doc = docOf(
      valid({
        name: 'my path',
        settings: { colour: 'red', profile: { kind: 'uniform', k1: 'junk' } },
      }),
    );
    expect(doc.settings).toEqual(DEFAULT_SETTINGS);
    expect(Object.keys(doc)).toEqual(['points', 'settings']);
    expect(Object.keys(doc.settings.profile)).toEqual(['kind']);
  });

  it('accepts range ends exactly and profile parameters that are equal', () => {
    const doc = docOf(
      valid({
        settings: { tension: 2, grain: 256, density: 0, speed: 1, profile: { kind: 'parabolic', t1: 0.5, t2: 0.5 } },
      }),
    );
    expect(doc.settings.tension).toBe(2);
    expect(doc.settings.profile).toEqual({ kind: 'parabolic', t1: 0.5, t2: 0.5 });
  });

  it('turns -0 into 0 so a saved document reads back identical', () => {
    const doc = docOf(valid({ points: [[-0, -0]], settings: { tension: -0 } }));
    expect(Object.is(doc.points[0]!.x, 0)).toBe(true);
    expect(Object.is(doc.settings.tension, 0)).toBe(true);
  });
});

describe('readJson and readValue, the halves of parseDocument an import runs as tasks of their own', () => {
  it('readJson checks the size and the JSON only; readValue validates what it parsed', () => {
    const doc: PathDocument = { points: [{ x: 1, y: 2 }], settings: DEFAULT_SETTINGS };
    expect(readJson('')).toEqual({ ok: false, error: 'The document is empty: expected Pathlab JSON.' });
    expect(readJson('   ')).toEqual({ ok: false, error: 'The document is empty: expected Pathlab JSON.' });
    const broken = readJson('{');
    expect(broken.ok).toBe(false);
    if (!broken.ok) expect(broken.error).toMatch(/^Not JSON: /);
    const tooBig = readJson(' '.repeat(MAX_DOCUMENT_BYTES + 1));
    expect(tooBig.ok).toBe(false);
    if (!tooBig.ok) expect(tooBig.error).toMatch(/^The document is .*over/);
    // A JSON string is a value like any other: readValue refuses it rather than reading it as text again.
    expect(readJson('"{}"')).toEqual({ ok: true, value: '{}' });
    expect(readValue('{}').ok).toBe(false);
    expect(readJson('[]')).toEqual({ ok: true, value: [] });
    expect(readValue([]).ok).toBe(false);
    const json = readJson(serialize(doc));
    expect(json).toEqual({ ok: true, value: JSON.parse(serialize(doc)) as unknown });
    if (json.ok) expect(readValue(json.value)).toEqual({ ok: true, doc });
  });

  it('a hostile value gives a message, not a throw', () => {
    const hostile = new Proxy(
      {},
      {
        ownKeys: () => {
          throw new Error('no keys');
        },
        getOwnPropertyDescriptor: () => {
          throw new Error('no keys');
        },
      },
    );
    expect(readValue(hostile)).toEqual({ ok: false, error: 'The document could not be read: no keys.' });
  });
});

describe('serialize', () => {
  const doc: PathDocument = {
    points: [
      { x: 0.1 + 0.2, y: -1e-300 },
      { x: 123456789.123, y: 5e-324 },
    ],
    settings: { ...DEFAULT_SETTINGS, kind: 'b-spline', profile: { kind: 'sine-pieces', k1: 0.25, k2: 0.75 } },
  };

  it('writes the format, the version, points as pairs and every setting', () => {
    const data = JSON.parse(serialize(doc)) as Record<string, unknown>;
    expect(data.format).toBe('pathlab');
    expect(data.version).toBe(2);
    expect(data.points).toEqual([
      [0.30000000000000004, -1e-300],
      [123456789.123, 5e-324],
    ]);
    expect(Object.keys(data.settings as object).sort()).toEqual(Object.keys(DEFAULT_SETTINGS).sort());
  });

  it('round-trips exactly, compact and pretty', () => {
    expect(docOf(serialize(doc))).toEqual(doc);
    expect(docOf(serialize(doc, { pretty: true }))).toEqual(doc);
    expect(docOf(serialize(EMPTY_DOCUMENT, { pretty: true }))).toEqual(EMPTY_DOCUMENT);
  });

  it('pretty output puts one point per line', () => {
    const lines = serialize(doc, { pretty: true }).split('\n');
    expect(lines).toContain('    [0.30000000000000004, -1e-300],');
    expect(lines).toContain('    [123456789.123, 5e-324]');
  });

  it('in steps, the same text as in one: any document, any step', () => {
    const whole = (d: PathDocument, perStep: number): { text: string; steps: number } => {
      const steps = serializeSteps(d, perStep);
      for (let n = 0; ; n++) {
        const r = steps.next();
        if (r.done) return { text: r.value, steps: n };
      }
    };
    fc.assert(
      fc.property(documentArb(), fc.integer({ min: 1, max: 12 }), (d, perStep) => {
        const { text, steps } = whole(d, perStep);
        expect(text).toBe(serialize(d));
        // A yield between slices, none after the last.
        expect(steps).toBe(Math.max(0, Math.ceil(d.points.length / perStep) - 1));
      }),
      { seed: SEED, numRuns: 200 },
    );
    expect(whole(EMPTY_DOCUMENT, 5).text).toBe(serialize(EMPTY_DOCUMENT));
    expect(whole(doc, 1).text).toBe(serialize(doc));
  });

  it("writes only a profile's own parameters", () => {
    const stray = { ...doc, settings: { ...doc.settings, profile: { kind: 'uniform', k1: 3 } as never } };
    expect(toSerialized(stray).settings.profile).toEqual({ kind: 'uniform' });
  });
});

describe('utf8Length', () => {
  it('counts UTF-8 bytes like TextEncoder', () => {
    for (const s of ['', 'abc', 'é', '€', '😀', 'a😀é€', '\ud800', '\udc00x', '\ud800\ud800']) {
      expect(utf8Length(s)).toBe(new TextEncoder().encode(s).length);
    }
  });
});

describe('the schema comment', () => {
  it('shows an example document that reads back as the default settings', () => {
    const source = readFileSync(new URL('../../src/document/schema.ts', import.meta.url), 'utf8');
    const block = /```json\n([\s\S]*?)```/.exec(source)?.[1];
    expect(block).toBeDefined();
    const json = (block ?? '').replace(/^ \*/gm, '');
    const r = parseDocument(json);
    expect(r.ok && r.doc.settings).toEqual(DEFAULT_SETTINGS);
  });
});
