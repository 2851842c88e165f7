import type { Ctx2D } from './context';

/** Where and how a sprite is drawn this frame: the same record for every sprite kind. */
export interface SpritePose {
  /** Centre of the sprite on the path, canvas px (after any view transform the caller applied). */
  x: number;
  y: number;
  /**
   * Rotation of the sprite, radians, clockwise positive on screen (y points down): the heading itself, or
   * the heading − π when mirrored (src/motion's HeadingState.angle). The art's nose points to +x.
   */
  angle: number;
  /** Drawn flipped left-to-right after the rotation, so that a sprite heading left is never upside down. */
  mirrored: boolean;
  /**
   * Odometer, px: total distance travelled, never decreasing (ping-pong adds both ways), so wheels and
   * legs always turn forwards.
   */
  odometer: number;
}

/**
 * Moves `ctx` into the sprite's frame: origin at the pose, +x along the heading, +y "down" for the sprite
 * (towards its wheels or feet). A mirrored sprite is rotated by heading − π and then flipped with
 * scale(−1, 1): its nose points along the heading and its wheels stay down, where rotating by the heading
 * alone would draw it upside down. The caller saves and restores the context.
 */
export function enterSpriteFrame(ctx: Ctx2D, pose: Readonly<SpritePose>): void {
  ctx.translate(pose.x, pose.y);
  ctx.rotate(pose.angle);
  if (pose.mirrored) ctx.scale(-1, 1);
}
