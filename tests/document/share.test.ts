import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { MAX_DOCUMENT_BYTES, serialize } from '../../src/document/schema';
import {
  decodeShareHash,
  encodeShareHash,
  fromBase64Url,
  shareData,
  toBase64Url,
  withoutShareData,
} from '../../src/document/share';
import { DEFAULT_SETTINGS, EMPTY_DOCUMENT, type PathDocument } from '../../src/document/types';
import { SEED, documentArb } from './arbitraries';

/** A generous ceiling for the heavy tests, not a speed claim: the machine is shared. */
const SLOW_TEST_TIMEOUT_MS = 120_000;

const doc: PathDocument = {
  points: [
    { x: 100, y: 200 },
    { x: 300.25, y: 140 },
    { x: 520, y: 360.125 },
  ],
  settings: { ...DEFAULT_SETTINGS, kind: 'bezier', closed: true, profile: { kind: 'parabolic', t1: 0.2, t2: 0.8 } },
};

async function deflateRaw(bytes: Uint8Array): Promise<Uint8Array> {
  const stream = new Blob([bytes as Uint8Array<ArrayBuffer>])
    .stream()
    .pipeThrough(new CompressionStream('deflate-raw'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

describe('base64url', () => {
  it('encodes the empty input as the empty text', () => {
    expect(toBase64Url(new Uint8Array())).toBe('');
    expect(fromBase64Url('')).toEqual(new Uint8Array());
  });

  it('uses only URL-safe characters and no padding', () => {
    const bytes = new Uint8Array([251, 255, 191, 0, 62, 63]);
    const text = toBase64Url(bytes);
    expect(text).toMatch(/^[A-Za-z0-9_-]+$/);
    expect(fromBase64Url(text)).toEqual(bytes);
  });

  it('rejects text outside the alphabet or of an impossible length', () => {
    expect(fromBase64Url('ab+c')).toBeNull();
    expect(fromBase64Url('ab/c')).toBeNull();
    expect(fromBase64Url('a')).toBeNull();
    expect(fromBase64Url('abc%')).toBeNull();
  });

  it('accepts padding, written as = or as %3D, only where it completes the last group', () => {
    const bytes = new Uint8Array([104, 105]); // "hi": base64 "aGk="
    expect(fromBase64Url('aGk')).toEqual(bytes);
    expect(fromBase64Url('aGk=')).toEqual(bytes);
    expect(fromBase64Url('aGk%3D')).toEqual(bytes);
    expect(fromBase64Url('aA==')).toEqual(new Uint8Array([104]));
    expect(fromBase64Url('aA%3d%3D')).toEqual(new Uint8Array([104]));
    expect(fromBase64Url('aGk==')).toBeNull();
    expect(fromBase64Url('aA=')).toBeNull();
    expect(fromBase64Url('aG=k')).toBeNull();
    expect(fromBase64Url('aGk===')).toBeNull();
  });

  it(
    'round-trips any bytes (seeded, 500 runs)',
    () => {
      fc.assert(
        fc.property(fc.uint8Array({ maxLength: 70_000 }), (bytes) => {
          expect(fromBase64Url(toBase64Url(bytes))).toEqual(bytes);
        }),
        { seed: SEED, numRuns: 500 },
      );
    },
    SLOW_TEST_TIMEOUT_MS,
  );
});

describe('shareData', () => {
  it('finds the doc parameter and ignores other hashes', () => {
    expect(shareData('')).toBeNull();
    expect(shareData('#')).toBeNull();
    expect(shareData('#section-2')).toBeNull();
    expect(shareData('#doc=zABC')).toBe('zABC');
    expect(shareData('#x=1&doc=jQQ')).toBe('jQQ');
    expect(shareData('doc=')).toBe('');
  });

  it('withoutShareData removes only the doc parameter', () => {
    expect(withoutShareData('')).toBe('');
    expect(withoutShareData('#doc=zABC')).toBe('');
    expect(withoutShareData('#a=1&doc=zABC')).toBe('#a=1');
    expect(withoutShareData('#doc=zABC&a=1&b')).toBe('#a=1&b');
    expect(withoutShareData('#section-2')).toBe('#section-2');
    expect(withoutShareData('#docs=1&doc=j')).toBe('#docs=1');
  });
});

describe('share links', () => {
  it('a hash without a document is not a share link', async () => {
    expect(await decodeShareHash('')).toBeNull();
    expect(await decodeShareHash('#top')).toBeNull();
  });

  it('round-trips the empty document and a small one, compressed and plain', async () => {
    for (const d of [EMPTY_DOCUMENT, doc]) {
      for (const compress of [true, false]) {
        const hash = await encodeShareHash(d, { compress });
        expect(hash).toMatch(compress ? /^#doc=z[A-Za-z0-9_-]+$/ : /^#doc=j[A-Za-z0-9_-]+$/);
        expect(await decodeShareHash(hash)).toEqual({ ok: true, doc: d });
      }
    }
  });

  it(
    'compresses a long path to well under its plain link',
    async () => {
      const long: PathDocument = {
        points: Array.from({ length: 1000 }, (_, i) => ({ x: i * 3, y: Math.round(200 + 100 * Math.sin(i / 20)) })),
        settings: DEFAULT_SETTINGS,
      };
      const hash = await encodeShareHash(long);
      const plain = await encodeShareHash(long, { compress: false });
      expect(plain.length).toBeGreaterThan(serialize(long).length);
      expect(hash.length).toBeLessThan(plain.length * 0.6);
      expect(await decodeShareHash(hash)).toEqual({ ok: true, doc: long });
    },
    SLOW_TEST_TIMEOUT_MS,
  );

  it(
    'round-trips random valid documents exactly (seeded, 300 runs)',
    async () => {
      await fc.assert(
        fc.asyncProperty(documentArb(30), async (d) => {
          expect(await decodeShareHash(await encodeShareHash(d))).toEqual({ ok: true, doc: d });
        }),
        { seed: SEED, numRuns: 300 },
      );
    },
    SLOW_TEST_TIMEOUT_MS,
  );

  it('explains a link with an unknown tag, bad characters or cut-short data', async () => {
    const good = await encodeShareHash(doc);
    const err = async (hash: string) => {
      const r = await decodeShareHash(hash);
      if (!r || r.ok) throw new Error(`expected an error for ${hash}`);
      expect(r.error).toMatch(/^This share link cannot be opened: /);
      return r.error;
    };
    expect(await err('#doc=')).toMatch(/unknown encoding/);
    expect(await err('#doc=qABCD')).toMatch(/unknown encoding/);
    expect(await err('#doc=zAB$D')).toMatch(/not base64url/);
    expect(await err(good.slice(0, good.length - 12))).toMatch(/damaged|does not decompress/);
  });

  it('opens a link whose data carries base64 padding', async () => {
    // JSON allows trailing spaces: one or two make the byte count no multiple of 3, so base64 needs padding.
    let json = serialize(doc);
    while (json.length % 3 === 0) json += ' ';
    const text = new TextEncoder().encode(json);
    const data = btoa(String.fromCharCode(...text))
      .replace(/\+/g, '-')
      .replace(/\//g, '_');
    expect(data).toMatch(/=$/); // the fixture must need padding for the test to mean anything
    expect(await decodeShareHash(`#doc=j${data}`)).toEqual({ ok: true, doc });
    expect(await decodeShareHash(`#doc=j${data.replace(/=/g, '%3D')}`)).toEqual({ ok: true, doc });
  });

  it('passes a schema error through, naming the field', async () => {
    const bad = new TextEncoder().encode('{"format":"pathlab","version":1,"points":[[1,2],[3,"x"]]}');
    const r = await decodeShareHash(`#doc=j${toBase64Url(bad)}`);
    expect(r).toEqual({ ok: false, error: expect.stringMatching(/points\[1\]\.y is not a finite number/) as unknown });
    const notUtf8 = await decodeShareHash(`#doc=j${toBase64Url(new Uint8Array([0x7b, 0xff, 0xfe]))}`);
    expect(notUtf8).toEqual({ ok: false, error: expect.stringMatching(/not UTF-8/) as unknown });
  });

  it(
    'stops decompressing past the size limit (no decompression bomb)',
    async () => {
      const bomb = await deflateRaw(new Uint8Array(MAX_DOCUMENT_BYTES + 1).fill(0x20));
      const hash = `#doc=z${toBase64Url(bomb)}`;
      expect(hash.length).toBeLessThan(20_000);
      const r = await decodeShareHash(hash);
      expect(r).toEqual({ ok: false, error: expect.stringMatching(/larger than 10\.0 MB/) as unknown });
    },
    SLOW_TEST_TIMEOUT_MS,
  );
});
