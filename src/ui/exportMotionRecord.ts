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

/** Frames encoded between two yields to the page, so that Cancel and the progress bar stay live. */
const FRAMES_PER_YIELD = 4;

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
  const source = new CanvasSource(canvas, { codec: choice.codec, quality });
  output.addVideoTrack(source, { frameRate: fps });
  try {
    await output.start();
    for (let k = 0; k < count; k++) {
      if (signal.aborted) throw aborted();
      job.drawFrame(k);
      await source.add(k / fps, 1 / fps);
      job.onProgress(k + 1);
      if (k % FRAMES_PER_YIELD === FRAMES_PER_YIELD - 1) {
        await new Promise((resolve) => setTimeout(resolve, 0));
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
