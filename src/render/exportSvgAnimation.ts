// The motion as an animated SVG file (SMIL, https://www.w3.org/TR/SVG11/animate.html): the sprite rides the
// exact Bézier path with <animateMotion> whose keyPoints/keyTimes reproduce the motion profile, turned by a
// keyed rotation and flipped by a discrete scale for the mirror — the same keyframes as the CSS animation.
import type { LoopMode, TraversalSamples } from '../motion';
import { escapeXml, formatNumber } from './exportSvg';
import { motionKeyframes } from './motionKeyframes';
import { THEME } from './theme';

export interface SvgAnimationInput {
  /** The path as SVG path data (bezierPathData). */
  readonly pathData: string;
  /** One traversal sampled densely (sampleTraversal at a high rate). */
  readonly samples: TraversalSamples;
  /** Path length, px. */
  readonly length: number;
  readonly loop: LoopMode;
  /** The frame around the path, world px. */
  readonly box: { readonly x: number; readonly y: number; readonly width: number; readonly height: number };
  /** The sprite picture (a data: URL), facing +x, centred in a `size` × `size` px square. */
  readonly sprite: { readonly url: string; readonly size: number };
  readonly title?: string;
}

const f = formatNumber;
/** A fraction for keyTimes and keyPoints, to 1e-6, clamped to [0, 1]. */
const unit = (v: number): string => f(Math.min(1, Math.max(0, v)));

/**
 * The animated SVG of one traversal. keyPoints are fractions of the path's length, keyTimes fractions of
 * the traversal's time, both from motionKeyframes (within DISTANCE_TOLERANCE px of Pathlab at every sample).
 * @throws RangeError when the traversal takes no time.
 */
export function exportSvgAnimation(input: SvgAnimationInput): string {
  const { box, sprite, length } = input;
  const keys = motionKeyframes(input.samples, length, input.loop);
  const T = keys.duration;
  const repeat = input.loop === 'once' ? 'repeatCount="1" fill="freeze"' : 'repeatCount="indefinite"';
  const timing = `begin="0s" dur="${f(T)}s" ${repeat}`;
  const times = (list: readonly (readonly [number, unknown])[]): string => list.map(([t]) => unit(t / T)).join(';');
  const points = keys.distance.map(([, s]) => unit(s / length)).join(';');
  const angles = keys.heading.map(([, a]) => f(a)).join(';');
  // Discrete: each value holds from its key time to the next; the closing key repeats the last value.
  const mirror = keys.mirror.map(([, m]) => (m ? '1 -1' : '1 1')).join(';');
  const half = sprite.size / 2;
  const title = escapeXml(input.title ?? 'Pathlab animation');
  return [
    '<?xml version="1.0" encoding="UTF-8"?>',
    `<svg xmlns="http://www.w3.org/2000/svg" viewBox="${f(box.x)} ${f(box.y)} ${f(box.width)} ${f(box.height)}" width="${f(box.width)}" height="${f(box.height)}">`,
    `  <title>${title}</title>`,
    `  <rect x="${f(box.x)}" y="${f(box.y)}" width="${f(box.width)}" height="${f(box.height)}" fill="${THEME.background}"/>`,
    `  <path id="pathlab-path" d="${input.pathData}" fill="none" stroke="${THEME.curve}" stroke-width="${THEME.curveWidth}" stroke-linecap="round" stroke-linejoin="round"/>`,
    '  <g id="pathlab-sprite">',
    `    <animateMotion ${timing} calcMode="linear" keyPoints="${points}" keyTimes="${times(keys.distance)}">`,
    '      <mpath href="#pathlab-path"/>',
    '    </animateMotion>',
    '    <g>',
    `      <animateTransform attributeName="transform" type="rotate" ${timing} calcMode="linear" values="${angles}" keyTimes="${times(keys.heading)}"/>`,
    '      <g>',
    `        <animateTransform attributeName="transform" type="scale" ${timing} calcMode="discrete" values="${mirror}" keyTimes="${times(keys.mirror)}"/>`,
    `        <image href="${sprite.url}" x="${f(-half)}" y="${f(-half)}" width="${f(sprite.size)}" height="${f(sprite.size)}"/>`,
    '      </g>',
    '    </g>',
    '  </g>',
    '</svg>',
    '',
  ].join('\n');
}
