import type { SpriteKind } from '../document';
import { CAR_SIZE, WALKER_SIZE, drawSprite, loadSprite } from './drawSprite';

/** The side of the square a sprite picture fills, CSS px: room for the car or the walker turned any way. */
export const SPRITE_BOX = Math.ceil(1.25 * Math.max(CAR_SIZE, WALKER_SIZE));

/**
 * The `kind` sprite as the app draws it, at rest and facing +x, centred in a SPRITE_BOX-px square, as a PNG
 * `resolution` times as fine (for a sharp picture on HiDPI screens).
 */
export async function spriteImage(kind: SpriteKind, resolution = 2): Promise<Blob> {
  await loadSprite(kind);
  const side = SPRITE_BOX * resolution;
  const canvas = new OffscreenCanvas(side, side);
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('This browser gives no offscreen 2D canvas to draw the sprite on.');
  ctx.setTransform(resolution, 0, 0, resolution, 0, 0);
  drawSprite(ctx, kind, { x: SPRITE_BOX / 2, y: SPRITE_BOX / 2, angle: 0, mirrored: false, odometer: 0 }, 1);
  return canvas.convertToBlob({ type: 'image/png' });
}
