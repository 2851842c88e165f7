/** Where and how a sprite is drawn this frame: the same record for every sprite kind. */
export interface SpritePose {
  /** Centre of the sprite on the path, canvas px (after any view transform the caller applied). */
  x: number;
  y: number;
  /** Heading, radians: 0 = nose towards +x, clockwise positive on screen (y points down). */
  angle: number;
  /** Drawn mirrored (flipped top-to-bottom in its own frame) so that it is never upside down. */
  mirrored: boolean;
  /**
   * Odometer, px: total distance travelled, never decreasing (ping-pong adds both ways), so wheels and
   * legs always turn forwards.
   */
  odometer: number;
}

/**
 * Moves `ctx` into the sprite's frame: origin at the pose, +x along the heading, +y "down" for the sprite
 * (towards its wheels or feet). Mirroring is scale(1, −1) after the rotation: a sprite heading left
 * (angle ≈ π) would otherwise be drawn upside down. The caller saves and restores the context.
 */
export function enterSpriteFrame(ctx: CanvasRenderingContext2D, pose: SpritePose): void {
  ctx.translate(pose.x, pose.y);
  ctx.rotate(pose.angle);
  if (pose.mirrored) ctx.scale(1, -1);
}

