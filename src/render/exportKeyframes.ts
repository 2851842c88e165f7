// One traversal's keyframes as files an animation tool reads: CSV and JSON, a row per frame.
import { headingIn, type HeadingConvention, type TraversalSamples } from '../motion';
import { formatNumber } from './exportSvg';

/**
 * The CSV header: seconds, px along the path, world px, degrees (0 = right, in the heading convention the
 * panel shows: counter-clockwise with y up in the math one, clockwise in the screen one), 0/1, px/s.
 */
export const KEYFRAME_COLUMNS = ['t', 's', 'x', 'y', 'angle', 'mirrored', 'speed'] as const;

/**
 * The keyframes as CSV (RFC 4180: comma-separated, CRLF line ends), numbers to 1e-6; `angle` in
 * `convention` (the samples' own angles are in the screen convention).
 */
export function keyframesCsv(k: TraversalSamples, convention: HeadingConvention): string {
  const f = formatNumber;
  const rows = [KEYFRAME_COLUMNS.join(',')];
  for (let i = 0; i < k.t.length; i++) {
    rows.push(
      `${f(k.t[i]!)},${f(k.s[i]!)},${f(k.x[i]!)},${f(k.y[i]!)},${f(headingIn(convention, k.angle[i]!))},${k.mirrored[i]!},${f(k.speed[i]!)}`,
    );
  }
  return `${rows.join('\r\n')}\r\n`;
}

/** What keyframesJson writes: the frame rate, the traversal's time and target speed, and the rows. */
export interface KeyframesFile {
  readonly fps: number;
  /** s */
  readonly duration: number;
  /** px/s */
  readonly targetSpeed: number;
  /** The convention the angles are in. */
  readonly headingConvention: HeadingConvention;
  readonly columns: typeof KEYFRAME_COLUMNS;
  readonly frames: readonly {
    t: number;
    s: number;
    x: number;
    y: number;
    angle: number;
    mirrored: boolean;
    speed: number;
  }[];
}

/** The same keyframes as JSON: one object per frame with the CSV's columns, numbers to 1e-6. */
export function keyframesJson(k: TraversalSamples, convention: HeadingConvention): string {
  const r = (v: number): number => Number(formatNumber(v));
  const frames: KeyframesFile['frames'][number][] = [];
  for (let i = 0; i < k.t.length; i++) {
    frames.push({
      t: r(k.t[i]!),
      s: r(k.s[i]!),
      x: r(k.x[i]!),
      y: r(k.y[i]!),
      angle: r(headingIn(convention, k.angle[i]!)),
      mirrored: k.mirrored[i] === 1,
      speed: r(k.speed[i]!),
    });
  }
  const file: KeyframesFile = {
    fps: k.fps,
    duration: r(k.duration),
    targetSpeed: k.target,
    headingConvention: convention,
    columns: KEYFRAME_COLUMNS,
    frames,
  };
  return `${JSON.stringify(file, null, 1)}\n`;
}
