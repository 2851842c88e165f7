// The motion exports in the File section: "Record video" (with "Frame rate" and "Video size"), "Export
// keyframes" (CSV), "Keyframes JSON", "Export CSS animation", "Copy CSS" and "Export SVG animation". The code that writes the
// files and encodes the video is loaded on first use; this module only builds the controls.
import './exportMotion.css';
import type { PathDocument, Store } from '../document';
import { FRAME_RATES, type FrameRate } from '../motion';
import type { PathModel } from '../path';
import type { View } from '../view';
import { el, selectControl } from './controls';
import type { ActionContext, MotionExportKit } from './exportMotionActions';
import type { MessageLevel } from './panelTypes';

/** The video sizes offered: the editor canvas as it is (device px), or a fixed HD size. */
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
  const svg = button('Export SVG animation');
  const buttons = el('div', 'pl-file-buttons');
  buttons.append(record, keyframes, keyframesJson, css, copyCss, svg);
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

  type Actions = typeof import('./exportMotionActions');
  /** Loads the actions and the kit, and gives the context to act in; null when there is no path. */
  const prepare = async (what: string): Promise<[Actions, ActionContext] | null> => {
    const doc = drivable(what);
    if (!doc) return null;
    const [actions, kit] = await Promise.all([import('./exportMotionActions'), options.load()]);
    return [actions, { doc, model, fps: fps(), kit, say }];
  };
  const action = (what: string, act: (a: Actions, c: ActionContext) => unknown) =>
    run(async () => {
      const ready = await prepare(what);
      if (ready) await act(...ready);
    });
  keyframes.addEventListener(
    'click',
    action('export', (a, c) => {
      a.saveKeyframes(c, 'csv');
    }),
    { signal },
  );
  keyframesJson.addEventListener(
    'click',
    action('export', (a, c) => {
      a.saveKeyframes(c, 'json');
    }),
    { signal },
  );
  css.addEventListener(
    'click',
    action('export', (a, c) => a.saveCssAnimation(c)),
    { signal },
  );
  svg.addEventListener(
    'click',
    action('export', (a, c) => a.saveSvgAnimation(c)),
    { signal },
  );
  copyCss.addEventListener(
    'click',
    action('copy', (a, c) => a.copyCssAnimation(c)),
    { signal },
  );

  // --- Video: one recording at a time, with a progress bar and Cancel while it runs ------------------
  let recording: AbortController | null = null;
  const setRecording = (on: boolean): void => {
    record.disabled = on;
    progressRow.hidden = !on;
    if (on) progress.value = 0;
  };
  const recordVideo = async (): Promise<void> => {
    if (recording) return;
    const job = new AbortController();
    recording = job;
    setRecording(true);
    try {
      const ready = await prepare('record');
      if (!ready) return;
      const [actions, context] = ready;
      await actions.recordTraversal(context, {
        size: size.value(),
        canvas: options.canvas(),
        onStart: (count) => {
          progress.max = count;
        },
        onProgress: (done) => {
          progress.value = done;
        },
        signal: job.signal,
      });
    } catch (e) {
      if (e instanceof DOMException && e.name === 'AbortError') say('Recording cancelled: no video was saved.', 'info');
      else if (e instanceof Error && e.name === 'DownloadError') say(e.message, 'error');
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
