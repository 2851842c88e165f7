import type { SpritePose } from '../motion';
import type { Ctx2D } from './context';

/**
 * Moves `ctx` into the sprite's frame: origin at the pose, +x along the heading, +y "down" for the sprite
 * (towards its wheels or feet). A mirrored sprite is rotated by heading − π and then flipped with
 * scale(−1, 1): its nose points along the heading and its wheels stay down, where rotating by the heading
 * alone would draw it upside down. `angle` is the rotation to use (default the pose's own; the walker passes
 * a limited lean). `lift` (px, in the sprite's frame) moves the origin up by that much, so that a sprite whose
 * ground line is `lift` below its art's centre stands on the path point. The caller saves and restores the
 * context.
 */
export function enterSpriteFrame(ctx: Ctx2D, pose: Readonly<SpritePose>, angle = pose.angle, lift = 0): void {
  ctx.translate(pose.x, pose.y);
  ctx.rotate(angle);
  if (pose.mirrored) ctx.scale(-1, 1);
  if (lift !== 0) ctx.translate(0, -lift);
}
