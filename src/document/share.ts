/**
 * @file The document in a URL hash, and back.
 *
 * A share link is `…#doc=<tag><data>`: the compact schema JSON (schema.ts), UTF-8, then
 * - tag `z`: compressed with `CompressionStream('deflate-raw')` (every current browser; path JSON
 *   shrinks 3–5×), or
 * - tag `j`: uncompressed, where the browser has no CompressionStream,
 * and `<data>` is base64url (RFC 4648 §5: only `A–Z a–z 0–9 - _`, safe in any URL), written without
 * padding; padding (`=`, or `%3D` where a chat app escaped it) is accepted when reading.
 * Decoding never trusts the link: the data is size-capped before and during decompression (no
 * decompression bomb: the compressed bytes go in small slices and reading stops as soon as the output
 * passes the limit), must be valid UTF-8, and then goes through parseDocument like any file.
 */
import { MAX_DOCUMENT_BYTES, formatBytes, parseDocument, serialize, type ParseResult } from './schema';
import { SHARE_PARAM, shareData } from './shareHash';
import type { PathDocument } from './types';

export { SHARE_PARAM, shareData, withoutShareData } from './shareHash';

/** Longest hash data read, characters (base64 of the size limit). */
const MAX_HASH_CHARS = Math.ceil((MAX_DOCUMENT_BYTES * 4) / 3) + 8;

/** Bytes → base64url, no padding. */
export function toBase64Url(bytes: Uint8Array): string {
  let binary = '';
  const CHUNK = 0x8000; // String.fromCharCode's argument count stays well under engine limits
  for (let i = 0; i < bytes.length; i += CHUNK) {
    binary += String.fromCharCode(...bytes.subarray(i, i + CHUNK));
  }
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

/**
 * The base64url text without its padding (`=` or `%3D`, optional), or null when it is not base64url:
 * a character outside the alphabet, an impossible length, or padding that does not complete the last
 * group of four (RFC 4648 §3.2). Checks only: decodes nothing.
 */
function unpadded(data: string): string | null {
  const padded = data.replace(/(?:=|%3D){1,2}$/i, (pad) => pad.replace(/%3D/gi, '='));
  const text = padded.replace(/={1,2}$/, '');
  if (!/^[A-Za-z0-9_-]*$/.test(text) || text.length % 4 === 1) return null;
  if (padded.length !== text.length && padded.length % 4 !== 0) return null;
  return text;
}

/** base64url (padding optional: `=` or `%3D`) → bytes; null when the text is not base64url. */
export function fromBase64Url(data: string): Uint8Array | null {
  const text = unpadded(data);
  if (text === null) return null;
  let binary: string;
  try {
    binary = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
  } catch {
    return null;
  }
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  return bytes;
}

/** Reads a byte stream to its end; null as soon as it exceeds `limit` bytes. */
async function readAll(stream: ReadableStream<Uint8Array>, limit: number): Promise<Uint8Array | null> {
  const reader = stream.getReader();
  const chunks: Uint8Array[] = [];
  let total = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    total += value.length;
    if (total > limit) {
      await reader.cancel();
      return null;
    }
    chunks.push(value);
  }
  const out = new Uint8Array(total);
  let at = 0;
  for (const c of chunks) {
    out.set(c, at);
    at += c.length;
  }
  return out;
}

/**
 * Compressed bytes fed to the decompressor per step. A browser's DecompressionStream inflates each input
 * chunk to its end in one task, and deflate expands at most 1032:1 (RFC 1951: a 258-byte match per ~2
 * bits), so a 1 KB slice yields at most ~1 MB per task: a bomb is stopped about ten slices past the
 * start, holding little more than the 10 MB limit in memory. The base64 text is decoded slice by slice
 * too, so a bomb's megabytes of text are never decoded at all.
 */
const INFLATE_SLICE_BYTES = 1023;

/**
 * Work between two yields to the event loop, ms. Stream reads resolve as microtasks, so without a yield
 * the whole decompression would run as one task however it is sliced.
 */
const YIELD_AFTER_MS = 8;

const nextTask = (): Promise<void> =>
  new Promise((resolve) => {
    setTimeout(resolve, 0);
  });

/**
 * Unpadded base64url `text` (checked by unpadded) as a stream of decoded slices, made only as the reader
 * pulls, yielding to the event loop after every {@link YIELD_AFTER_MS} of work.
 */
function decodedSlices(text: string, bytesPerSlice: number): ReadableStream<Uint8Array> {
  const step = (bytesPerSlice / 3) * 4; // whole groups of four characters
  let at = 0;
  let since = performance.now();
  return new ReadableStream<Uint8Array>(
    {
      async pull(controller) {
        if (performance.now() - since > YIELD_AFTER_MS) {
          await nextTask();
          since = performance.now();
        }
        if (at >= text.length) {
          controller.close();
          return;
        }
        const bytes = fromBase64Url(text.slice(at, at + step));
        at += step;
        if (bytes) controller.enqueue(bytes);
        else controller.error(new TypeError('not base64url'));
      },
    },
    { highWaterMark: 0 },
  );
}

/** The DOM typings declare the codecs' writable side as BufferSource, which Uint8Array is. */
const codecPair = (codec: CompressionStream | DecompressionStream): ReadableWritablePair<Uint8Array, Uint8Array> =>
  codec as unknown as ReadableWritablePair<Uint8Array, Uint8Array>;

/** The hash (starting with `#`) that carries `doc`. `compress: false` forces the plain `j` form. */
export async function encodeShareHash(doc: PathDocument, options: { compress?: boolean } = {}): Promise<string> {
  const utf8 = new TextEncoder().encode(serialize(doc));
  const canCompress = typeof CompressionStream === 'function' && options.compress !== false;
  if (!canCompress) return `#${SHARE_PARAM}=j${toBase64Url(utf8)}`;
  const packed = await readAll(
    new Blob([utf8]).stream().pipeThrough(codecPair(new CompressionStream('deflate-raw'))),
    Infinity,
  );
  return `#${SHARE_PARAM}=z${toBase64Url(packed!)}`;
}

const failed = (why: string): ParseResult => ({ ok: false, error: `This share link cannot be opened: ${why}` });

/**
 * Reads the document from a URL hash. null when the hash carries no document; otherwise the document or
 * an error a user can act on. Never throws.
 */
export async function decodeShareHash(hash: string): Promise<ParseResult | null> {
  try {
    const data = shareData(hash);
    if (data === null) return null;
    if (data.length > MAX_HASH_CHARS) return failed(`it is longer than ${formatBytes(MAX_DOCUMENT_BYTES)} allows.`);
    const tag = data.charAt(0);
    if (tag !== 'z' && tag !== 'j')
      return failed('it was not made by Pathlab (unknown encoding), or it was cut short.');
    const body = unpadded(data.slice(1));
    if (body === null) return failed('its data is damaged (not base64url); was the link copied in full?');
    let utf8: Uint8Array | null;
    if (tag === 'z') {
      if (typeof DecompressionStream !== 'function') return failed('this browser cannot decompress it.');
      try {
        const inflated = decodedSlices(body, INFLATE_SLICE_BYTES).pipeThrough(
          codecPair(new DecompressionStream('deflate-raw')),
        );
        utf8 = await readAll(inflated, MAX_DOCUMENT_BYTES);
      } catch {
        return failed('its data is damaged (it does not decompress); was the link copied in full?');
      }
      if (!utf8) return failed(`its document is larger than ${formatBytes(MAX_DOCUMENT_BYTES)}.`);
    } else {
      utf8 = fromBase64Url(body);
      if (!utf8) return failed('its data is damaged (not base64url); was the link copied in full?');
    }
    let text: string;
    try {
      text = new TextDecoder('utf-8', { fatal: true }).decode(utf8);
    } catch {
      return failed('its data is damaged (not UTF-8 text).');
    }
    const result = parseDocument(text);
    return result.ok ? result : failed(result.error);
  } catch (e) {
    return failed(e instanceof Error ? e.message : String(e));
  }
}
