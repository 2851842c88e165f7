// The motion as a standalone web page: CSS only, no script. The sprite follows the exact Bézier form of
// the path with CSS Motion Path (https://www.w3.org/TR/motion-1/): `offset-path: path("…")`, keyframed
// `offset-distance` (the motion profile), `offset-rotate` (the heading, smoothing included) and a
// keyframed flip for the mirror, all taken from Pathlab's own step of the animation.
import type { LoopMode, TraversalSamples } from '../motion';
import { escapeXml, formatNumber } from './exportSvg';
import { motionKeyframes } from './motionKeyframes';
import { THEME } from './theme';

export interface CssAnimationInput {
  /** The path as SVG/CSS path data (bezierPathData). */
  readonly pathData: string;
  /** One traversal sampled densely (sampleTraversal at a high rate: the keyframes are chosen from it). */
  readonly samples: TraversalSamples;
  /** Path length, px. */
  readonly length: number;
  /** 'once' plays one run and stays at the end; 'loop' and 'ping-pong' repeat their traversal. */
  readonly loop: LoopMode;
  /** The frame around the path, world px: the page shows this box. */
  readonly box: { readonly x: number; readonly y: number; readonly width: number; readonly height: number };
  /** The sprite picture (a data: URL), facing +x, centred in a `size` × `size` px square. */
  readonly sprite: { readonly url: string; readonly size: number };
  /** The page's title. */
  readonly title?: string;
}

export interface CssAnimation {
  /** The stylesheet: stage, path, sprite and its keyframes. */
  readonly css: string;
  /** The markup that goes with it: the stage with the path drawn as inline SVG and the sprite. */
  readonly markup: string;
  /** A standalone HTML page with both. */
  readonly html: string;
  /** How many keyframes each property has. */
  readonly keyframes: { readonly distance: number; readonly heading: number; readonly mirror: number };
}

const f = formatNumber;
/** A keyframe selector, percent of the animation with 1e-4 % steps. */
const pct = (t: number, total: number): string => `${String(Math.round((t / total) * 1e6) / 1e4)}%`;

/**
 * The CSS animation of one traversal, from its motionKeyframes: the page is at Pathlab's distance at every
 * sample within DISTANCE_TOLERANCE and its heading within HEADING_TOLERANCE.
 * @throws RangeError when the traversal takes no time.
 */
export function exportCssAnimation(input: CssAnimationInput): CssAnimation {
  const { box, sprite } = input;
  const keys = motionKeyframes(input.samples, input.length, input.loop);
  const T = keys.duration;
  const distance = keys.distance.map(([t, s]) => `  ${pct(t, T)} { offset-distance: ${f(s)}px; }`);
  const rotate = keys.heading.map(([t, a]) => `  ${pct(t, T)} { offset-rotate: ${f(a)}deg; }`);
  // The mirror, as Pathlab draws it (rotate by heading − 180°, then flip left-to-right), is a rotation by
  // the heading and a flip upside down: steps hold each keyframe's value until the next.
  const mirror = keys.mirror.map(([t, m]) => `  ${pct(t, T)} { transform: ${m ? 'scaleY(-1)' : 'none'}; }`);

  const count = input.loop === 'once' ? '1' : 'infinite';
  const duration = `${f(T)}s`;
  const css = [
    '.pathlab-stage {',
    '  position: relative;',
    `  width: ${f(box.width)}px;`,
    `  height: ${f(box.height)}px;`,
    '  overflow: hidden;',
    `  background: ${THEME.background};`,
    '}',
    '.pathlab-stage > svg { position: absolute; left: 0; top: 0; }',
    "/* World px: the path data below is in Pathlab's coordinates. */",
    `.pathlab-world { position: absolute; left: ${f(-box.x)}px; top: ${f(-box.y)}px; }`,
    '.pathlab-sprite {',
    '  position: absolute;',
    '  left: 0;',
    '  top: 0;',
    `  width: ${f(sprite.size)}px;`,
    `  height: ${f(sprite.size)}px;`,
    `  background: url("${sprite.url}") center / contain no-repeat;`,
    `  offset-path: path("${input.pathData}");`,
    '  offset-anchor: 50% 50%;',
    '  offset-distance: 0px;',
    `  animation:`,
    `    pathlab-distance ${duration} linear ${count} both,`,
    `    pathlab-heading ${duration} linear ${count} both,`,
    `    pathlab-mirror ${duration} steps(1, end) ${count} both;`,
    '}',
    '@media (prefers-reduced-motion: reduce) {',
    '  .pathlab-sprite { animation-play-state: paused; }',
    '}',
    '@keyframes pathlab-distance {',
    ...distance,
    '}',
    '@keyframes pathlab-heading {',
    ...rotate,
    '}',
    '@keyframes pathlab-mirror {',
    ...mirror,
    '}',
    '',
  ].join('\n');
  const title = escapeXml(input.title ?? 'Pathlab animation');
  const markup = [
    `<div class="pathlab-stage" role="img" aria-label="${title}">`,
    `  <svg xmlns="http://www.w3.org/2000/svg" viewBox="${f(box.x)} ${f(box.y)} ${f(box.width)} ${f(box.height)}" width="${f(box.width)}" height="${f(box.height)}" aria-hidden="true">`,
    `    <path d="${input.pathData}" fill="none" stroke="${THEME.curve}" stroke-width="${THEME.curveWidth}" stroke-linecap="round" stroke-linejoin="round"/>`,
    '  </svg>',
    '  <div class="pathlab-world"><div class="pathlab-sprite"></div></div>',
    '</div>',
    '',
  ].join('\n');
  const html = [
    '<!doctype html>',
    '<html lang="en">',
    '<head>',
    '<meta charset="utf-8">',
    '<meta name="viewport" content="width=device-width, initial-scale=1">',
    `<title>${title}</title>`,
    '<style>',
    'body { margin: 0; }',
    css,
    '</style>',
    '</head>',
    '<body>',
    markup,
    '</body>',
    '</html>',
    '',
  ].join('\n');
  return {
    css,
    markup,
    html,
    keyframes: { distance: distance.length, heading: rotate.length, mirror: mirror.length },
  };
}
