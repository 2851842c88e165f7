// The sprite the document asks for (car or walker), drawn at its pose at a constant size on screen.
import type { SpriteAnchor, SpriteKind } from '../document';
import { drawCar } from './car';
import type { Ctx2D } from './context';
import type { SpritePose } from '../motion';
import { drawWalker } from './walker';

/** Car length, nose to tail, CSS px. */
export const CAR_SIZE = 56;
/** Walker height, head to sole, CSS px. */
export const WALKER_SIZE = 46;

/** Draws one sprite at `pose` on a context carrying the world transform; `size` in the same px as the pose. */
export type DrawSprite = (ctx: Ctx2D, pose: Readonly<SpritePose>, style: SpriteStyle) => void;

/** How big to draw a sprite and where it stands: on the path point or centred on it. */
export interface SpriteStyle {
  size: number;
  anchor: SpriteAnchor;
}

/** Each sprite kind's drawing and its size on screen, CSS px. */
const SPRITES: Readonly<Record<SpriteKind, { draw: DrawSprite; size: number }>> = {
  car: { draw: drawCar, size: CAR_SIZE },
  walker: { draw: drawWalker, size: WALKER_SIZE },
};

/** The style handed to the sprite's drawing: one record, rewritten each frame. */
const style: SpriteStyle = { size: 0, anchor: 'path' };

/**
 * Draws the `kind` sprite at `pose` (world px) on a context carrying the world transform of a view zoomed by
 * `scale` (screen px per world px, > 0), standing on the pose point or centred on it (`anchor`). The size is
 * divided by the zoom, so the sprite keeps its CSS px size on screen whatever the zoom. Leaves the context's
 * state as it found it.
 */
export function drawSprite(
  ctx: Ctx2D,
  kind: SpriteKind,
  pose: Readonly<SpritePose>,
  scale: number,
  anchor: SpriteAnchor = 'path',
): void {
  const sprite = SPRITES[kind];
  style.size = sprite.size / scale;
  style.anchor = anchor;
  ctx.save();
  sprite.draw(ctx, pose, style);
  ctx.restore();
}
