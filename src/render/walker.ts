// The walker sprite, drawn in code: a side-view figure whose gait advances with the distance walked.
// Art is laid out 100 units tall (see walkerGait.ts), facing +x, and scaled to the requested height.
import type { SpriteAnchor } from '../document';
import type { Ctx2D } from './context';
import type { SpritePose } from '../motion';
import { enterSpriteFrame } from './enterSpriteFrame';
import { createWalkerJoints, GROUND_Y, STRIDE, walkerJoints, walkerPhase } from './walkerGait';

export interface WalkerStyle {
  /** Height of the figure, head to sole, px. */
  size: number;
  /** 'path': the soles on the pose point; 'centre', or left out: the figure's middle on it. */
  anchor?: SpriteAnchor;
}

/** The walker's largest lean with the slope, rad: beyond it he stays upright rather than tipping over. */
export const MAX_LEAN = (25 * Math.PI) / 180;

/**
 * The walker's rotation for a sprite rotation `angle` (the heading, or heading − π when mirrored, rad):
 * he leans with the slope up to ±MAX_LEAN, so on a steep or vertical stretch he still stands upright.
 */
export function walkerLean(angle: number): number {
  return Math.max(-MAX_LEAN, Math.min(MAX_LEAN, angle));
}

/** Distance the walker covers per gait cycle, px, for a figure `size` px tall. */
export function walkerStride(size: number): number {
  return (size * STRIDE) / 100;
}

const joints = createWalkerJoints();
const SKIN = '#f2c7a5';
const SKIN_FAR = '#d6a682';
const HAIR = '#3b2a20';
const SHIRT = '#2f7fc1';
const SHIRT_FAR = '#235f91';
const TROUSERS = '#34405a';
const TROUSERS_FAR = '#252e42';
const SHOE = '#1e1f24';

// The shadow gradient belongs to a context: built once per context, not per frame.
const shadows = new WeakMap<Ctx2D, CanvasGradient>();
function shadowFor(ctx: Ctx2D): CanvasGradient {
  let g = shadows.get(ctx);
  if (!g) {
    g = ctx.createRadialGradient(0, 0, 0, 0, 0, 24);
    g.addColorStop(0, 'rgba(20, 24, 32, 0.38)');
    g.addColorStop(1, 'rgba(20, 24, 32, 0)');
    shadows.set(ctx, g);
  }
  return g;
}

function limb(
  ctx: Ctx2D,
  x0: number,
  y0: number,
  x1: number,
  y1: number,
  x2: number,
  y2: number,
  colour: string,
  width: number,
): void {
  ctx.beginPath();
  ctx.moveTo(x0, y0);
  ctx.lineTo(x1, y1);
  ctx.lineTo(x2, y2);
  ctx.strokeStyle = colour;
  ctx.lineWidth = width;
  ctx.stroke();
}

// An arm: sleeve to the elbow, then the bare forearm and hand.
function arm(
  ctx: Ctx2D,
  x0: number,
  y0: number,
  x1: number,
  y1: number,
  x2: number,
  y2: number,
  sleeve: string,
  skin: string,
): void {
  ctx.beginPath();
  ctx.moveTo(x1, y1);
  ctx.lineTo(x2, y2);
  ctx.strokeStyle = skin;
  ctx.lineWidth = 5;
  ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(x0, y0);
  ctx.lineTo(x1, y1);
  ctx.strokeStyle = sleeve;
  ctx.lineWidth = 6.5;
  ctx.stroke();
}

function shoe(ctx: Ctx2D, x: number, y: number): void {
  ctx.beginPath();
  ctx.ellipse(x + 3, y - 2.2, 6, 2.8, 0, 0, 2 * Math.PI);
  ctx.fillStyle = SHOE;
  ctx.fill();
}

/**
 * Draws the walker at `pose`: his soles on the pose point (anchor 'path') or his middle on it, upright and
 * leaning with the slope by at most MAX_LEAN, facing the heading, mirrored when the pose says so, gait phase from the odometer (feet planted, no sliding), with a soft shadow at its feet. Leaves the
 * context's state as it found it.
 */
export function drawWalker(ctx: Ctx2D, pose: Readonly<SpritePose>, style: WalkerStyle): void {
  if (!(style.size > 0)) return;
  const k = style.size / 100;
  const j = walkerJoints(walkerPhase(pose.odometer, walkerStride(style.size)), joints);

  ctx.save();
  enterSpriteFrame(ctx, pose, walkerLean(pose.angle), style.anchor === 'path' ? GROUND_Y * k : 0);
  ctx.scale(k, k);
  ctx.lineCap = 'round';
  ctx.lineJoin = 'round';

  // Shadow: a soft ellipse on the ground under the figure.
  ctx.save();
  ctx.translate(0, GROUND_Y);
  ctx.scale(1, 0.18);
  ctx.beginPath();
  ctx.arc(0, 0, 24, 0, 2 * Math.PI);
  ctx.fillStyle = shadowFor(ctx);
  ctx.fill();
  ctx.restore();

  const sx = 2;
  // Far side first, so the near limbs overlap it.
  arm(ctx, sx, j.shoulderY + 2, j.elbowBx, j.elbowBy, j.handBx, j.handBy, SHIRT_FAR, SKIN_FAR);
  limb(ctx, 0, j.hipY, j.kneeBx, j.kneeBy, j.footBx, j.footBy - 2, TROUSERS_FAR, 8.5);
  shoe(ctx, j.footBx, j.footBy);

  // Torso: a rounded shirt from hip to shoulder.
  ctx.beginPath();
  ctx.moveTo(0, j.hipY);
  ctx.lineTo(sx, j.shoulderY + 3);
  ctx.strokeStyle = SHIRT;
  ctx.lineWidth = 14;
  ctx.stroke();
  // Belt.
  ctx.beginPath();
  ctx.moveTo(-6.5, j.hipY - 1);
  ctx.lineTo(6.5, j.hipY - 1);
  ctx.strokeStyle = '#5a3b22';
  ctx.lineWidth = 2.6;
  ctx.stroke();

  limb(ctx, 0, j.hipY, j.kneeAx, j.kneeAy, j.footAx, j.footAy - 2, TROUSERS, 8.5);
  shoe(ctx, j.footAx, j.footAy);

  // Head: neck, face, hair over the back and top, an eye and a nose towards the heading.
  const hx = sx + 2;
  const hy = j.shoulderY - 13;
  ctx.beginPath();
  ctx.moveTo(sx, j.shoulderY);
  ctx.lineTo(hx, hy);
  ctx.strokeStyle = SKIN;
  ctx.lineWidth = 5;
  ctx.stroke();
  ctx.beginPath();
  ctx.arc(hx, hy, 9, 0, 2 * Math.PI);
  ctx.fillStyle = SKIN;
  ctx.fill();
  ctx.beginPath();
  ctx.arc(hx, hy, 9.4, Math.PI * 0.72, Math.PI * 1.9);
  ctx.quadraticCurveTo(hx + 1, hy - 5, hx - 4, hy - 2);
  ctx.closePath();
  ctx.fillStyle = HAIR;
  ctx.fill();
  ctx.beginPath();
  ctx.arc(hx + 5, hy - 1, 1.2, 0, 2 * Math.PI);
  ctx.fillStyle = '#222';
  ctx.fill();

  arm(ctx, sx, j.shoulderY + 2, j.elbowAx, j.elbowAy, j.handAx, j.handAy, SHIRT, SKIN);

  ctx.restore();
}
