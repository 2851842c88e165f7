// What the motion export buttons do: sample one traversal and write keyframes, a CSS animation page, or a
// video. Loaded on the first click (a chunk of its own); the video encoder is a further chunk.
import type { PathDocument } from '../document';
import { createTraversal, sampleTraversal, type FrameRate } from '../motion';
import type { PathModel } from '../path';
import type { View } from '../view';
import { downloadBlob } from './download';
import type { VideoSize } from './exportMotion';
import type { MessageLevel } from './panelTypes';

/** What the exports draw and write with (src/render/motionExports.ts), loaded by main.ts's `load`. */
export type MotionExportKit = typeof import('../render/motionExports');

/** The CSS animation's keyframes are chosen from samples this many per second. */
const CSS_SAMPLE_RATE = 240;

/** What an action works on: the document and path, the chosen settings, the kit and the alert region. */
export interface ActionContext {
  readonly doc: PathDocument;
  readonly model: PathModel;
  readonly fps: FrameRate;
  readonly kit: MotionExportKit;
  readonly say: (text: string, level: MessageLevel) => void;
}

/** Saves one traversal's keyframes at the frame rate as CSV or JSON. */
export function saveKeyframes(c: ActionContext, format: 'csv' | 'json'): void {
  const samples = sampleTraversal(c.doc.settings, c.model, c.fps);
  const convention = c.doc.settings.headingConvention;
  const text = format === 'csv' ? c.kit.keyframesCsv(samples, convention) : c.kit.keyframesJson(samples, convention);
  const type = format === 'csv' ? 'text/csv' : 'application/json';
  downloadBlob(() => new Blob([text], { type }), { what: 'keyframes', extension: format });
  c.say(
    `Saved ${samples.t.length} keyframes at ${c.fps} fps (one traversal, ${samples.duration.toFixed(2)} s).`,
    'info',
  );
}

function dataUrl(blob: Blob): Promise<string> {
  return new Promise<string>((resolve, reject) => {
    const reader = new FileReader();
    reader.onload = () => {
      resolve(typeof reader.result === 'string' ? reader.result : '');
    };
    reader.onerror = () => {
      reject(new Error('The sprite picture could not be read.'));
    };
    reader.readAsDataURL(blob);
  });
}

/** What the CSS and SVG animations are made from: the path, one traversal sampled densely, the sprite. */
async function animationInput(c: ActionContext): Promise<Parameters<MotionExportKit['exportCssAnimation']>[0]> {
  const { kit, model, doc } = c;
  const url = await dataUrl(await kit.spriteImage(doc.settings.sprite));
  return {
    pathData: kit.bezierPathData(model.spline),
    samples: sampleTraversal(doc.settings, model, CSS_SAMPLE_RATE),
    length: model.arc.length,
    loop: doc.settings.loop,
    box: kit.curveBox(model.spline, kit.SPRITE_BOX / 2 + 8),
    sprite: { url, size: kit.SPRITE_BOX },
  };
}

async function cssAnimation(c: ActionContext): Promise<ReturnType<MotionExportKit['exportCssAnimation']>> {
  return c.kit.exportCssAnimation(await animationInput(c));
}

/** Saves the animation as an SVG file animated with animateMotion (SMIL). */
export async function saveSvgAnimation(c: ActionContext): Promise<void> {
  const svg = c.kit.exportSvgAnimation(await animationInput(c));
  downloadBlob(() => new Blob([svg], { type: 'image/svg+xml' }), { what: 'animation', extension: 'svg' });
  c.say('Saved the SVG animation: open the SVG file in a browser.', 'info');
}

/** Saves the CSS animation as a standalone HTML page. */
export async function saveCssAnimation(c: ActionContext): Promise<void> {
  const animation = await cssAnimation(c);
  downloadBlob(() => new Blob([animation.html], { type: 'text/html' }), { what: 'animation', extension: 'html' });
  c.say('Saved the CSS animation: open the HTML file in a browser.', 'info');
}

/** Puts the CSS animation's style and markup on the clipboard. */
export async function copyCssAnimation(c: ActionContext): Promise<void> {
  const animation = await cssAnimation(c);
  try {
    await navigator.clipboard.writeText(`<style>\n${animation.css}</style>\n${animation.markup}`);
  } catch {
    throw new Error('The CSS was not copied: this page may not use the clipboard. Use Export CSS animation.');
  }
  c.say('Copied the CSS animation (style and markup) to the clipboard.', 'info');
}

const even = (v: number): number => Math.max(2, 2 * Math.round(v / 2));

/** The video's size, px: the canvas in device px, or a fixed size; even, as H.264 needs. */
function videoSize(choice: VideoSize, canvas: { width: number; height: number; dpr: number }): [number, number] {
  if (choice === '1280x720') return [1280, 720];
  if (choice === '1920x1080') return [1920, 1080];
  return [even(canvas.width * canvas.dpr), even(canvas.height * canvas.dpr)];
}

export interface RecordOptions {
  readonly size: VideoSize;
  readonly canvas: { readonly view: View; readonly width: number; readonly height: number; readonly dpr: number };
  /** Called once with the frame count, then after each frame with the frames done. */
  readonly onStart: (count: number) => void;
  readonly onProgress: (done: number) => void;
  readonly signal: AbortSignal;
}

/**
 * Records one traversal offline, frame k at t = k / fps, drawn as the app draws it, and saves the video.
 * @throws what the encoder throws (no WebCodecs, no codec for the size, an AbortError when cancelled).
 */
export async function recordTraversal(c: ActionContext, o: RecordOptions): Promise<void> {
  const { doc, model, kit, fps } = c;
  const recorder = await import('./exportMotionRecord');
  // Every frame draws the sprite: its drawing must be loaded first (the walker is a chunk of its own).
  await kit.loadSprite(doc.settings.sprite);
  const traversal = createTraversal(doc.settings, model, fps);
  const [width, height] = videoSize(o.size, o.canvas);
  const frames = kit.createVideoFrameCanvas({
    picture: kit.pathPicture(doc, model),
    view: o.canvas.view,
    canvasWidth: o.canvas.width,
    canvasHeight: o.canvas.height,
    width,
    height,
    sprite: doc.settings.sprite,
    spriteAnchor: doc.settings.spriteAnchor,
  });
  o.onStart(traversal.count);
  const result = await recorder.recordVideo({
    canvas: frames.canvas,
    fps,
    count: traversal.count,
    drawFrame: (k) => {
      const state = traversal.frame(k);
      frames.draw(state.pose, state.visible);
    },
    onProgress: o.onProgress,
    signal: o.signal,
  });
  downloadBlob(result.blob, { what: 'video', extension: result.extension });
  c.say(
    `Saved a ${width}×${height} video: ${traversal.count} frames at ${fps} fps (${(traversal.count / fps).toFixed(2)} s).`,
    'info',
  );
}
