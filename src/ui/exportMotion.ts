// The motion exports in the File section: "Record video" (with "Frame rate" and "Video size"), "Export
// keyframes" (CSV), "Keyframes JSON", "Export CSS animation", "Copy CSS" and "Export SVG animation". The code that writes the
// files and encodes the video is loaded on first use; this module only builds the controls.
import './exportMotion.css';
import type { PathDocument, Store } from '../document';
import { FRAME_RATES, type FrameRate } from '../motion/types';
import type { PathModel } from '../path';
import type { View } from '../view';
import { el, selectControl } from './controls';
import type { MotionExportKit } from './exportMotionActions';
import type { MotionAction, MotionExportControls } from './exportMotionHandlers';
import { onFirstUse } from './onFirstUse';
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

  /** The document to export, or null (with a message) when there is nothing to move along. */
  const drivable = (what: string): PathDocument | null => {
    if (model.spline.segmentCount > 0 && model.arc.length > 0) return store.doc;
    say(`There is nothing to ${what}: draw a path of at least two points first.`, 'error');
    return null;
  };
  const controls: MotionExportControls = {
    model,
    load: options.load,
    canvas: options.canvas,
    say,
    fps: () => Number(rate.value()) as FrameRate,
    size: () => size.value(),
    record,
    progress,
    progressRow,
    recording: null,
  };
  // What the buttons do is a chunk of its own, loaded on the first click (with the files' writers).
  const handlers = onFirstUse(
    () => import('./exportMotionHandlers'),
    'The motion exports',
    (text) => {
      say(text, 'error');
    },
  );
  const onClick = (b: HTMLButtonElement, which: MotionAction, what: string): void => {
    b.addEventListener(
      'click',
      () => {
        // A second click while a recording runs does nothing (the button is disabled then, too).
        if (which === 'record' && controls.recording) return;
        const doc = drivable(what);
        if (!doc) return;
        void handlers().then((h) => h?.runMotionAction(which, doc, controls));
      },
      { signal },
    );
  };
  onClick(keyframes, 'keyframes', 'export');
  onClick(keyframesJson, 'keyframesJson', 'export');
  onClick(css, 'css', 'export');
  onClick(svg, 'svg', 'export');
  onClick(copyCss, 'copyCss', 'copy');
  onClick(record, 'record', 'record');
  cancel.addEventListener(
    'click',
    () => {
      controls.recording?.abort();
    },
    { signal },
  );

  return {
    destroy() {
      controls.recording?.abort();
      listening.abort();
    },
  };
}
