// What the motion export buttons do when clicked: load the actions and the writers, run one, and report
// its outcome; the video with its progress bar and Cancel. Loaded on the first click (src/ui/exportMotion.ts
// builds the buttons and checks there is a path first).
import type { PathDocument } from '../document';
import type { FrameRate } from '../motion';
import type { PathModel } from '../path';
import type { View } from '../view';
import type { VideoSize } from './exportMotion';
import type { ActionContext, MotionExportKit } from './exportMotionActions';
import type { MessageLevel } from './panelTypes';

/** The motion export buttons: "Export keyframes", "Keyframes JSON", "Export CSS animation", "Copy CSS", "Export SVG animation" and "Record video". */
export type MotionAction = 'keyframes' | 'keyframesJson' | 'css' | 'copyCss' | 'svg' | 'record';

/** The controls and settings the actions read and write (built by setupExportMotion). */
export interface MotionExportControls {
  readonly model: PathModel;
  /** Loads the drawing and writing functions (a dynamic import, passed in by main.ts). */
  readonly load: () => Promise<MotionExportKit>;
  /** The editor canvas's view and size (CSS px, device px per CSS px), read when a recording starts. */
  readonly canvas: () => { readonly view: View; readonly width: number; readonly height: number; readonly dpr: number };
  readonly say: (text: string, level: MessageLevel) => void;
  /** The chosen "Frame rate" and "Video size". */
  readonly fps: () => FrameRate;
  readonly size: () => VideoSize;
  readonly record: HTMLButtonElement;
  readonly progress: HTMLProgressElement;
  readonly progressRow: HTMLElement;
  /** The recording under way (one at a time), aborted by Cancel; null when none. */
  recording: AbortController | null;
}

const message = (e: unknown): string => (e instanceof Error ? e.message : String(e));

type Actions = typeof import('./exportMotionActions');

/** Runs the `which` button's action on `doc` (a document with a path); failures go to the alert. */
export async function runMotionAction(which: MotionAction, doc: PathDocument, c: MotionExportControls): Promise<void> {
  if (which === 'record') {
    await recordVideo(doc, c);
    return;
  }
  try {
    const [a, context] = await prepare(doc, c);
    if (which === 'keyframes') a.saveKeyframes(context, 'csv');
    else if (which === 'keyframesJson') a.saveKeyframes(context, 'json');
    else if (which === 'css') await a.saveCssAnimation(context);
    else if (which === 'svg') await a.saveSvgAnimation(context);
    else await a.copyCssAnimation(context);
  } catch (e) {
    c.say(message(e), 'error');
  }
}

/** Loads the actions and the kit, and gives the context to act in. */
async function prepare(doc: PathDocument, c: MotionExportControls): Promise<[Actions, ActionContext]> {
  const [actions, kit] = await Promise.all([import('./exportMotionActions'), c.load()]);
  return [actions, { doc, model: c.model, fps: c.fps(), kit, say: c.say }];
}

function setRecording(c: MotionExportControls, on: boolean): void {
  c.record.disabled = on;
  c.progressRow.hidden = !on;
  if (on) c.progress.value = 0;
}

/** Records one traversal with a progress bar and Cancel; one recording at a time. */
async function recordVideo(doc: PathDocument, c: MotionExportControls): Promise<void> {
  if (c.recording) return;
  const job = new AbortController();
  c.recording = job;
  setRecording(c, true);
  try {
    const [actions, context] = await prepare(doc, c);
    await actions.recordTraversal(context, {
      size: c.size(),
      canvas: c.canvas(),
      onStart: (count) => {
        c.progress.max = count;
      },
      onProgress: (done) => {
        c.progress.value = done;
      },
      signal: job.signal,
    });
  } catch (e) {
    if (e instanceof DOMException && e.name === 'AbortError') c.say('Recording cancelled: no video was saved.', 'info');
    else if (e instanceof Error && e.name === 'DownloadError') c.say(e.message, 'error');
    else c.say(`The video was not recorded: ${message(e)}`, 'error');
  } finally {
    c.recording = null;
    setRecording(c, false);
  }
}
