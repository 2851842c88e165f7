// The motion exports in the File section: "Record video" (with "Frame rate" and "Video size"), "Export
// keyframes" (CSV), "Keyframes JSON", "Export CSS animation" and "Copy CSS". The code that writes the
// files and encodes the video is loaded on first use; this module only builds the controls.
import './exportMotion.css';
import type { PathDocument, Store } from '../document';
import { FRAME_RATES, createTraversal, sampleTraversal, type FrameRate } from '../motion';
import type { PathModel } from '../path';
import type { View } from '../view';
import { el, selectControl } from './controls';
import { downloadBlob } from './download';
import { exportFileName } from './exportFileName';
import type { MessageLevel } from './panelTypes';

/** What the exports draw and write with (src/render/motionExports.ts), loaded on first use. */
export type MotionExportKit = typeof import('../render/motionExports');

export const VIDEO_SIZES = ['canvas', '1280x720', '1920x1080'] as const;
export type VideoSize = (typeof VIDEO_SIZES)[number];
const VIDEO_SIZE_LABELS: Readonly<Record<VideoSize, string>> = {
  canvas: 'The canvas',
  '1280x720': '1280 × 720',
  '1920x1080': '1920 × 1080',
};
const FRAME_RATE_VALUES = FRAME_RATES.map(String) as readonly `${FrameRate}`[];
const FRAME_RATE_LABELS = Object.fromEntries(FRAME_RATE_VALUES.map((v) => [v, `${v} fps`])) as Record<
  `${FrameRate}`,
  string
>;

/** The CSS animation's keyframes are chosen from samples this many per second. */
const CSS_SAMPLE_RATE = 240;

export interface ExportMotionOptions {
  /** The File section: the controls are appended to it. */
  readonly section: HTMLElement;
  readonly store: Store;
  readonly model: PathModel;
  /** The editor canvas's view and size (CSS px, device px per CSS px), read when a recording starts. */
  readonly canvas: () => { readonly view: View; readonly width: number; readonly height: number; readonly dpr: number };
  /** Loads the drawing and writing functions (a dynamic import, passed in by main.ts). */
  readonly load: () => Promise<MotionExportKit>;
  /** Shows a message in the panel's alert region. */
  readonly say: (text: string, level: MessageLevel) => void;
}

export interface ExportMotion {
  /** Removes the controls' listeners and cancels a recording under way. */
  destroy(): void;
}

function button(label: string): HTMLButtonElement {
  const b = el('button', 'pl-button', label);
  b.type = 'button';
  return b;
}

const even = (v: number): number => Math.max(2, 2 * Math.round(v / 2));

/** The video's size, px: the canvas in device px, or a fixed size; even, as H.264 needs. */
function videoSize(choice: VideoSize, canvas: { width: number; height: number; dpr: number }): [number, number] {
  if (choice === '1280x720') return [1280, 720];
  if (choice === '1920x1080') return [1920, 1080];
  return [even(canvas.width * canvas.dpr), even(canvas.height * canvas.dpr)];
}

const message = (e: unknown): string => (e instanceof Error ? e.message : String(e));

/** Builds the motion exports' controls in the File section and wires them. */
export function setupExportMotion(options: ExportMotionOptions): ExportMotion {
  const { store, model, say } = options;
  const listening = new AbortController();
  const signal = listening.signal;

  const root = el('div', 'pl-export-motion');
  const rate = selectControl('Frame rate', FRAME_RATE_VALUES, FRAME_RATE_LABELS);
  rate.select.value = '30';
  const size = selectControl('Video size', VIDEO_SIZES, VIDEO_SIZE_LABELS);
  const record = button('Record video');
  const keyframes = button('Export keyframes');
  const keyframesJson = button('Keyframes JSON');
  const css = button('Export CSS animation');
  const copyCss = button('Copy CSS');
  const buttons = el('div', 'pl-file-buttons');
  buttons.append(record, keyframes, keyframesJson, css, copyCss);
  const progressRow = el('div', 'pl-export-progress');
  const progress = el('progress');
  progress.setAttribute('aria-label', 'Recording');
  progress.max = 1;
  progress.value = 0;
  const cancel = button('Cancel');
  progressRow.append(progress, cancel);
  progressRow.hidden = true;
  root.append(rate.row, size.row, buttons, progressRow);
  options.section.append(root);

  const fps = (): FrameRate => Number(rate.value()) as FrameRate;
  /** The document and path to export, or null (with a message) when there is nothing to move along. */
  const drivable = (what: string): PathDocument | null => {
    if (model.spline.segmentCount > 0 && model.arc.length > 0) return store.doc;
    say(`There is nothing to ${what}: draw a path of at least two points first.`, 'error');
    return null;
  };
  const run = (task: () => Promise<void>) => () => {
    task().catch((e: unknown) => {
      say(message(e), 'error');
    });
  };

  // --- Keyframes ------------------------------------------------------------------------------------
  const saveKeyframes = async (format: 'csv' | 'json'): Promise<void> => {
    const doc = drivable('export');
    if (!doc) return;
    const kit = await options.load();
    const samples = sampleTraversal(doc.settings, model, fps());
    const text = format === 'csv' ? kit.keyframesCsv(samples) : kit.keyframesJson(samples);
    const type = format === 'csv' ? 'text/csv' : 'application/json';
    downloadBlob(new Blob([text], { type }), exportFileName('keyframes', format));
    say(
      `Saved ${samples.t.length} keyframes at ${fps()} fps (one traversal, ${samples.duration.toFixed(2)} s).`,
      'info',
    );
  };
  keyframes.addEventListener(
    'click',
    run(() => saveKeyframes('csv')),
    { signal },
  );
  keyframesJson.addEventListener(
    'click',
    run(() => saveKeyframes('json')),
    { signal },
  );

  // --- CSS animation --------------------------------------------------------------------------------
  const cssAnimation = async (doc: PathDocument): Promise<ReturnType<MotionExportKit['exportCssAnimation']>> => {
    const kit = await options.load();
    const blob = await kit.spriteImage(doc.settings.sprite);
    const url = await new Promise<string>((resolve, reject) => {
      const reader = new FileReader();
      reader.onload = () => {
        resolve(typeof reader.result === 'string' ? reader.result : '');
      };
      reader.onerror = () => {
        reject(new Error('The sprite picture could not be read.'));
      };
      reader.readAsDataURL(blob);
    });
    const box = kit.curveBox(model.spline, kit.SPRITE_BOX / 2 + 8);
    return kit.exportCssAnimation({
      pathData: kit.bezierPathData(model.spline),
      samples: sampleTraversal(doc.settings, model, CSS_SAMPLE_RATE),
      length: model.arc.length,
      loop: doc.settings.loop,
      box,
      sprite: { url, size: kit.SPRITE_BOX },
    });
  };
  css.addEventListener(
    'click',
    run(async () => {
      const doc = drivable('export');
      if (!doc) return;
      const animation = await cssAnimation(doc);
      downloadBlob(new Blob([animation.html], { type: 'text/html' }), exportFileName('animation', 'html'));
      say('Saved the CSS animation: open the HTML file in a browser.', 'info');
    }),
    { signal },
  );
  copyCss.addEventListener(
    'click',
    run(async () => {
      const doc = drivable('copy');
      if (!doc) return;
      const animation = await cssAnimation(doc);
      try {
        await navigator.clipboard.writeText(`<style>\n${animation.css}</style>\n${animation.markup}`);
      } catch {
        throw new Error('The CSS was not copied: this page may not use the clipboard. Use Export CSS animation.');
      }
      say('Copied the CSS animation (style and markup) to the clipboard.', 'info');
    }),
    { signal },
  );

  // --- Video ----------------------------------------------------------------------------------------
  let recording: AbortController | null = null;
  const setRecording = (on: boolean): void => {
    record.disabled = on;
    progressRow.hidden = !on;
    if (on) progress.value = 0;
  };
  const recordVideo = async (): Promise<void> => {
    const doc = drivable('record');
    if (!doc || recording) return;
    const job = new AbortController();
    recording = job;
    setRecording(true);
    try {
      const [kit, recorder] = await Promise.all([options.load(), import('./exportMotionRecord')]);
      const rate = fps();
      const traversal = createTraversal(doc.settings, model, rate);
      const c = options.canvas();
      const [width, height] = videoSize(size.value(), c);
      const frames = kit.createVideoFrameCanvas({
        picture: kit.pathPicture(doc, model),
        view: c.view,
        canvasWidth: c.width,
        canvasHeight: c.height,
        width,
        height,
        sprite: doc.settings.sprite,
      });
      progress.max = traversal.count;
      const result = await recorder.recordVideo({
        canvas: frames.canvas,
        fps: rate,
        count: traversal.count,
        drawFrame: (k) => {
          const state = traversal.frame(k);
          frames.draw(state.pose, state.visible);
        },
        onProgress: (done) => {
          progress.value = done;
        },
        signal: job.signal,
      });
      downloadBlob(result.blob, exportFileName('video', result.extension));
      say(
        `Saved a ${width}×${height} video: ${traversal.count} frames at ${rate} fps (${(traversal.count / rate).toFixed(2)} s).`,
        'info',
      );
    } catch (e) {
      if (e instanceof DOMException && e.name === 'AbortError') say('Recording cancelled: no video was saved.', 'info');
      else say(`The video was not recorded: ${message(e)}`, 'error');
    } finally {
      recording = null;
      setRecording(false);
    }
  };
  record.addEventListener('click', () => void recordVideo(), { signal });
  cancel.addEventListener(
    'click',
    () => {
      recording?.abort();
    },
    { signal },
  );

  return {
    destroy() {
      recording?.abort();
      listening.abort();
    },
  };
}
