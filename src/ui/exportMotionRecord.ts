// Encoding frames into a video file with WebCodecs, muxed by Mediabunny (https://mediabunny.dev). Loaded
// on the first "Record video" (a chunk of its own): the initial page carries none of it.
import {
  BufferTarget,
  CanvasSource,
  Mp4OutputFormat,
  Output,
  Quality,
  WebMOutputFormat,
  canEncodeVideo,
  type VideoCodec,
} from 'mediabunny';

/** What to encode: `count` frames at `fps`, each painted onto `canvas` by `drawFrame(k)`. */
export interface RecordJob {
  readonly canvas: OffscreenCanvas;
  readonly fps: number;
  readonly count: number;
  drawFrame(k: number): void;
  /** Called after each frame is encoded: frames done so far. */
  onProgress(done: number): void;
  /** Aborting it stops the recording (the promise rejects with an AbortError). */
  readonly signal: AbortSignal;
}

export interface Recording {
  readonly blob: Blob;
  /** 'mp4' (H.264) or 'webm' (VP9). */
  readonly extension: 'mp4' | 'webm';
}

/** The containers tried in order: H.264 in MP4 plays nearly everywhere; VP9 in WebM where H.264 is absent. */
const CHOICES: readonly { codec: VideoCodec; extension: Recording['extension'] }[] = [
  { codec: 'avc', extension: 'mp4' },
  { codec: 'vp9', extension: 'webm' },
];

/**
 * The longest the loop keeps the page busy between two yields, ms: Cancel and the progress bar stay live.
 * Waiting for the encoder (its queue is full) yields too, so on a slow machine this rarely fires.
 */
const YIELD_AFTER_MS = 40;

/** A key frame every this many seconds: seeking stays quick without bloating the file. */
const KEY_FRAME_INTERVAL_S = 2;

/**
 * How long to wait for a frame's packet before drawing the next, ms, and after how many such waits in a
 * row the recording stops waiting: an encoder that holds frames back (look-ahead) would never send it in
 * time, while a busy machine only now and then delays one.
 */
const PACKET_WAIT_MS = 1000;
const VAIN_WAITS = 3;

/** Lets the page handle its events (a click on Cancel) and repaint the progress bar. */
function yieldToPage(): Promise<void> {
  return new Promise((resolve) => setTimeout(resolve, 0));
}

/** Counts the encoder's packets and lets the recording wait for the n-th; false when it waited in vain. */
function packetCounter(): { onPacket: () => void; until: (n: number) => Promise<boolean> } {
  let packets = 0;
  let arrived: (() => void) | null = null;
  return {
    onPacket: () => {
      packets++;
      arrived?.();
    },
    until: (n) => {
      if (packets >= n) return Promise.resolve(true);
      return new Promise((resolve) => {
        const done = (ok: boolean): void => {
          clearTimeout(timer);
          arrived = null;
          resolve(ok);
        };
        const timer = setTimeout(() => {
          done(false);
        }, PACKET_WAIT_MS);
        arrived = () => {
          if (packets >= n) done(true);
        };
      });
    },
  };
}

function aborted(): DOMException {
  return new DOMException('The recording was cancelled.', 'AbortError');
}

/**
 * Encodes the job's frames (frame k at timestamp k / fps s, lasting 1 / fps s) as fast as the encoder
 * takes them, with H.264/MP4 where the browser encodes it, else VP9/WebM.
 * @throws Error with a message for the user when the browser has no WebCodecs or encodes neither codec.
 */
export async function recordVideo(job: RecordJob): Promise<Recording> {
  if (typeof VideoEncoder === 'undefined') {
    throw new Error(
      'This browser cannot encode video (it has no WebCodecs). Try a current Chrome, Edge, Firefox or Safari.',
    );
  }
  const { canvas, fps, count, signal } = job;
  const quality = new Quality('high');
  const size = { width: canvas.width, height: canvas.height, frameRate: fps, quality };
  let choice: (typeof CHOICES)[number] | undefined;
  for (const c of CHOICES) {
    if (await canEncodeVideo(c.codec, size)) {
      choice = c;
      break;
    }
  }
  if (!choice) {
    throw new Error(
      `This browser cannot encode a ${canvas.width}×${canvas.height} video as H.264 or VP9. Try a smaller video size.`,
    );
  }
  const output = new Output({
    format: choice.extension === 'mp4' ? new Mp4OutputFormat({ fastStart: 'in-memory' }) : new WebMOutputFormat(),
    target: new BufferTarget(),
  });
  // latencyMode stays 'quality' (the default): in 'realtime' an encoder may drop frames, and frame k must be
  // the instant k / fps. Mediabunny keeps the encoder's queue bounded (it waits while encodeQueueSize ≥ 4).
  const packets = packetCounter();
  const source = new CanvasSource(canvas, {
    codec: choice.codec,
    quality,
    keyFrameInterval: KEY_FRAME_INTERVAL_S,
    onEncodedPacket: packets.onPacket,
  });
  output.addVideoTrack(source, { frameRate: fps });
  try {
    await output.start();
    let lastYield = performance.now();
    let vainWaits = 0;
    for (let k = 0; k < count; k++) {
      if (signal.aborted) throw aborted();
      job.drawFrame(k);
      await source.add(k / fps, 1 / fps);
      // The frame shares the canvas's pixels until the encoder lets go of it; drawing the next frame before
      // then makes the browser copy the whole canvas first, which cost Chromium more than the encoding
      // itself (README, "Video faster than real time"). So the next frame waits for this one's packet.
      if (vainWaits < VAIN_WAITS) vainWaits = (await packets.until(k + 1)) ? 0 : vainWaits + 1;
      job.onProgress(k + 1);
      if (performance.now() - lastYield > YIELD_AFTER_MS) {
        await yieldToPage();
        lastYield = performance.now();
      }
    }
    if (signal.aborted) throw aborted();
    source.close();
    await output.finalize();
  } catch (error) {
    if (output.state !== 'finalized' && output.state !== 'canceled') await output.cancel();
    throw error;
  }
  const buffer = output.target.buffer;
  if (!buffer) throw new Error('The video encoder gave no file.');
  return { blob: new Blob([buffer], { type: await output.getMimeType() }), extension: choice.extension };
}
