import type { SpriteAnchor, SpriteKind } from '../document';
import type { SpritePose } from '../motion';
import type { Ctx2D } from './context';
import { drawSprite } from './drawSprite';

/**
 * Draws the `kind` sprite at `pose` as drawSprite does, at opacity `alpha` ∈ [0, 1]: a second sprite on the
 * same path (the uniform-u car) that must not hide the first. World transform set; leaves the context's
 * state as it found it.
 */
export function drawTranslucentSprite(
  ctx: Ctx2D,
  kind: SpriteKind,
  pose: Readonly<SpritePose>,
  scale: number,
  alpha: number,
  anchor?: SpriteAnchor,
): void {
  ctx.save();
  ctx.globalAlpha *= alpha;
  drawSprite(ctx, kind, pose, scale, anchor);
  ctx.restore();
}
