// One video frame as the app draws it: the static picture (grid, polygon, curve, markers, points) and the
// sprite at its pose, on a canvas of the video's size.
import type { SpriteAnchor, SpriteKind } from '../document';
import type { SpritePose } from '../motion';
import type { View } from '../view';
import { setWorldTransform } from './context';
import type { PathPicture } from './drawPath';
import { drawSprite } from './drawSprite';
import { createStaticLayer } from './staticLayer';

export interface VideoFrameScene {
  readonly picture: PathPicture;
  /** The view of the editor canvas, and its size in CSS px. */
  readonly view: View;
  readonly canvasWidth: number;
  readonly canvasHeight: number;
  /** The video's size, px (even numbers suit every encoder). */
  readonly width: number;
  readonly height: number;
  readonly sprite: SpriteKind;
  /** Where the sprite stands: on the path (the default) or centred on it, as the editor draws it. */
  readonly spriteAnchor?: SpriteAnchor;
}

export interface VideoFrameCanvas {
  /** The canvas each draw paints; its size is the video's. */
  readonly canvas: OffscreenCanvas;
  /** Paints the picture and, when `visible`, the sprite at `pose`. */
  draw(pose: Readonly<SpritePose>, visible: boolean): void;
}

/**
 * A canvas of the video's size showing what the editor canvas shows: the same view, scaled to fit the
 * video's size (device px per CSS px = the scale) and centred, so a 1920×1080 video of a smaller canvas is
 * the same picture, sharper, with more of the grid at the sides.
 */
export function createVideoFrameCanvas(scene: VideoFrameScene): VideoFrameCanvas {
  const { width, height } = scene;
  const canvas = new OffscreenCanvas(width, height);
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('This browser gives no offscreen 2D canvas to draw the video on.');
  const k = Math.min(width / scene.canvasWidth, height / scene.canvasHeight);
  const cssWidth = width / k;
  const cssHeight = height / k;
  const view: View = {
    scale: scene.view.scale,
    offsetX: scene.view.offsetX + (cssWidth - scene.canvasWidth) / 2,
    offsetY: scene.view.offsetY + (cssHeight - scene.canvasHeight) / 2,
  };
  const layer = createStaticLayer();
  layer.update({
    version: 0,
    picture: scene.picture,
    view,
    width: cssWidth,
    height: cssHeight,
    dpr: k,
    hint: '',
    live: null,
  });
  return {
    canvas,
    draw(pose, visible) {
      layer.blit(ctx);
      setWorldTransform(ctx, view, k);
      if (visible) drawSprite(ctx, scene.sprite, pose, view.scale, scene.spriteAnchor);
    },
  };
}
