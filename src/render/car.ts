// The car sprite, drawn in code: a small side-view hatchback whose wheels roll with the distance travelled.
// Art is laid out in a 100-unit box (x ∈ [−50, 50], nose at +x, y down) and scaled to the requested size.
import type { SpriteAnchor } from '../document';
import type { Ctx2D } from './context';
import type { SpritePose } from '../motion';
import { enterSpriteFrame } from './enterSpriteFrame';

/** Wheel radius and wheel centres in art units (the car is 100 units long). */
const WHEEL_R = 10;
const WHEEL_Y = 12;
const WHEEL_X = 29;
const ARCH_R = 12.5;
const SPOKES = 5;

export interface CarStyle {
  /** Length of the car, nose to tail, px. */
  size: number;
  /** Body colour, any CSS colour; default a warm red. */
  body?: string;
  /** Darker tone of the body colour for the sills, any CSS colour. */
  lower?: string;
  /** Outline, seams and handles, any CSS colour. */
  trim?: string;
  /** 'path': the tyres touch the path point; 'centre', or left out: the car's middle is on it. */
  anchor?: SpriteAnchor;
}

/** How far below the car's middle its tyres touch the road, px, for a car `size` px long. */
export function carGroundOffset(size: number): number {
  return (size * (WHEEL_Y + WHEEL_R)) / 100;
}

/** The wheel radius, px, of a car `size` px long. */
export function carWheelRadius(size: number): number {
  return (size * WHEEL_R) / 100;
}

/**
 * Wheel rotation, radians, after rolling `distance` px without slipping on wheels of radius `radius` px:
 * the arc the tyre lays on the road equals the distance, so the angle is s / r. Positive turns clockwise on
 * screen, which is forwards for a car heading +x with its wheels down. Wrapped to [0, 2π) so the angle stays
 * exact after hours of driving.
 */
export function wheelAngle(distance: number, radius: number): number {
  if (!(radius > 0) || !Number.isFinite(distance)) return 0;
  const turn = 2 * Math.PI;
  const a = (distance / radius) % turn;
  // A tiny negative remainder plus a turn rounds to a whole turn: wrap that to 0 too.
  return a < 0 ? (a + turn) % turn : a;
}

interface CarArt {
  body: Path2D;
  windowFront: Path2D;
  windowRear: Path2D;
  wells: Path2D;
}

interface CarPaints {
  bodyFill: CanvasGradient;
  glass: CanvasGradient;
  rim: CanvasGradient;
  shadow: CanvasGradient;
}

let art: CarArt | undefined;
// Gradients belong to a context; they are built once per context and colour, not per frame.
const paints = new WeakMap<Ctx2D, Map<string, Map<string, CarPaints>>>();

function buildArt(): CarArt {
  const body = new Path2D();
  body.moveTo(-47, 13);
  body.lineTo(-WHEEL_X - ARCH_R, 13);
  body.arc(-WHEEL_X, WHEEL_Y, ARCH_R, Math.PI, 0, false);
  body.lineTo(WHEEL_X - ARCH_R, 13);
  body.arc(WHEEL_X, WHEEL_Y, ARCH_R, Math.PI, 0, false);
  body.lineTo(47, 13);
  body.quadraticCurveTo(50.5, 12, 50.5, 7);
  body.quadraticCurveTo(51, -1, 45, -3.5); // nose
  body.quadraticCurveTo(36, -5.5, 28, -6.5); // bonnet
  body.quadraticCurveTo(20, -15, 14, -19); // windscreen
  body.quadraticCurveTo(0, -22.5, -20, -20.5); // roof
  body.quadraticCurveTo(-31, -14, -37, -7); // rear window
  body.quadraticCurveTo(-46, -6, -48.5, -3.5); // boot
  body.quadraticCurveTo(-51, 1, -50, 8);
  body.quadraticCurveTo(-49.5, 12.5, -47, 13);
  body.closePath();

  const windowFront = new Path2D();
  windowFront.moveTo(1.5, -18.2);
  windowFront.quadraticCurveTo(9, -18.2, 13, -16.5);
  windowFront.quadraticCurveTo(18, -12, 22.5, -6.5);
  windowFront.lineTo(1.5, -6.5);
  windowFront.closePath();

  const windowRear = new Path2D();
  windowRear.moveTo(-1.5, -18.3);
  windowRear.lineTo(-1.5, -6.5);
  windowRear.lineTo(-32, -6.5);
  windowRear.quadraticCurveTo(-26, -13, -19.5, -17.6);
  windowRear.quadraticCurveTo(-10, -18.6, -1.5, -18.3);
  windowRear.closePath();

  const wells = new Path2D();
  for (const cx of [-WHEEL_X, WHEEL_X]) {
    wells.moveTo(cx + ARCH_R, WHEEL_Y);
    wells.arc(cx, WHEEL_Y, ARCH_R, 0, Math.PI, true);
    wells.closePath();
  }
  return { body, windowFront, windowRear, wells };
}

function paintsFor(ctx: Ctx2D, bodyColour: string, lower: string): CarPaints {
  let byColour = paints.get(ctx);
  if (!byColour) {
    byColour = new Map();
    paints.set(ctx, byColour);
  }
  let byLower = byColour.get(bodyColour);
  if (!byLower) {
    byLower = new Map();
    byColour.set(bodyColour, byLower);
  }
  let p = byLower.get(lower);
  if (!p) {
    const bodyFill = ctx.createLinearGradient(0, -22, 0, 14);
    bodyFill.addColorStop(0, bodyColour);
    bodyFill.addColorStop(0.45, bodyColour);
    bodyFill.addColorStop(0.52, 'rgba(255, 255, 255, 0.55)'); // the shoulder line catches the light
    bodyFill.addColorStop(0.56, bodyColour);
    bodyFill.addColorStop(1, lower);
    const glass = ctx.createLinearGradient(0, -19, 0, -6);
    glass.addColorStop(0, '#d6ecfb');
    glass.addColorStop(1, '#5d7d99');
    const rim = ctx.createLinearGradient(0, -6.5, 0, 6.5);
    rim.addColorStop(0, '#f1f3f6');
    rim.addColorStop(1, '#8d949e');
    const shadow = ctx.createRadialGradient(0, 0, 0, 0, 0, 1);
    shadow.addColorStop(0, 'rgba(20, 24, 32, 0.42)');
    shadow.addColorStop(0.6, 'rgba(20, 24, 32, 0.2)');
    shadow.addColorStop(1, 'rgba(20, 24, 32, 0)');
    p = { bodyFill, glass, rim, shadow };
    byLower.set(lower, p);
  }
  return p;
}

function drawWheel(ctx: Ctx2D, cx: number, angle: number, rim: CanvasGradient): void {
  ctx.save();
  ctx.translate(cx, WHEEL_Y);
  ctx.beginPath();
  ctx.arc(0, 0, WHEEL_R, 0, 2 * Math.PI);
  ctx.fillStyle = '#22252b';
  ctx.fill();
  ctx.beginPath();
  ctx.arc(0, 0, WHEEL_R - 1.3, 0, 2 * Math.PI);
  ctx.strokeStyle = '#3b4049';
  ctx.lineWidth = 0.8;
  ctx.stroke();
  ctx.beginPath();
  ctx.arc(0, 0, 6.3, 0, 2 * Math.PI);
  ctx.fillStyle = rim;
  ctx.fill();
  ctx.rotate(angle);
  ctx.beginPath();
  for (let k = 0; k < SPOKES; k++) {
    const a = (k * 2 * Math.PI) / SPOKES;
    ctx.moveTo(1.6 * Math.cos(a), 1.6 * Math.sin(a));
    ctx.lineTo(5.6 * Math.cos(a), 5.6 * Math.sin(a));
  }
  ctx.strokeStyle = '#5f6773';
  ctx.lineWidth = 1.7;
  ctx.lineCap = 'round';
  ctx.stroke();
  ctx.beginPath();
  ctx.arc(0, 0, 2, 0, 2 * Math.PI);
  ctx.fillStyle = '#3d434c';
  ctx.fill();
  // A valve on the tyre: the turn stays readable even when the car is small.
  ctx.beginPath();
  ctx.arc(0, -(WHEEL_R - 1.3), 0.9, 0, 2 * Math.PI);
  ctx.fillStyle = '#c9ced6';
  ctx.fill();
  ctx.restore();
}

/**
 * Draws the car at `pose`: its tyres on the pose point (anchor 'path') or its middle on it, nose along the heading, mirrored when the pose says
 * so, wheels turned by the odometer (rolling without slipping), with a soft contact shadow. Leaves the
 * context's state as it found it.
 */
export function drawCar(ctx: Ctx2D, pose: Readonly<SpritePose>, style: CarStyle): void {
  if (!(style.size > 0)) return;
  art ??= buildArt();
  const bodyColour = style.body ?? '#d9412f';
  const trim = style.trim ?? '#7d2117';
  const p = paintsFor(ctx, bodyColour, style.lower ?? '#a32a1d');
  const k = style.size / 100;
  const spin = wheelAngle(pose.odometer, carWheelRadius(style.size));

  ctx.save();
  enterSpriteFrame(ctx, pose, pose.angle, style.anchor === 'path' ? carGroundOffset(style.size) : 0);
  ctx.scale(k, k);
  ctx.lineJoin = 'round';

  // Contact shadow: a soft ellipse under the wheels.
  ctx.save();
  ctx.translate(0, WHEEL_Y + WHEEL_R + 0.5);
  ctx.scale(52, 5.5);
  ctx.beginPath();
  ctx.arc(0, 0, 1, 0, 2 * Math.PI);
  ctx.fillStyle = p.shadow;
  ctx.fill();
  ctx.restore();

  ctx.fillStyle = '#15171b';
  ctx.fill(art.wells);
  drawWheel(ctx, -WHEEL_X, spin, p.rim);
  drawWheel(ctx, WHEEL_X, spin, p.rim);

  ctx.fillStyle = p.bodyFill;
  ctx.fill(art.body);
  ctx.strokeStyle = trim;
  ctx.lineWidth = 1.3;
  ctx.stroke(art.body);

  ctx.fillStyle = p.glass;
  ctx.fill(art.windowFront);
  ctx.fill(art.windowRear);
  ctx.strokeStyle = '#2a323d';
  ctx.lineWidth = 0.9;
  ctx.stroke(art.windowFront);
  ctx.stroke(art.windowRear);

  // Glint across the glass, door seam, handles, bumpers, lights.
  ctx.beginPath();
  ctx.moveTo(6, -17);
  ctx.lineTo(10, -8);
  ctx.moveTo(-14, -17.5);
  ctx.lineTo(-10, -8);
  ctx.strokeStyle = 'rgba(255, 255, 255, 0.55)';
  ctx.lineWidth = 1.6;
  ctx.lineCap = 'round';
  ctx.stroke();

  ctx.beginPath();
  ctx.moveTo(0, -18.4);
  ctx.lineTo(0, 10);
  ctx.moveTo(WHEEL_X - ARCH_R - 1, -6.5);
  ctx.quadraticCurveTo(WHEEL_X - ARCH_R + 1, 2, WHEEL_X - ARCH_R - 1, 10);
  ctx.strokeStyle = trim;
  ctx.lineWidth = 0.8;
  ctx.stroke();

  ctx.fillStyle = trim;
  ctx.fillRect(-9, -3.8, 5, 1.4);
  ctx.fillRect(8, -3.8, 5, 1.4);

  ctx.fillStyle = '#3a3f47';
  ctx.beginPath();
  ctx.roundRect(43.5, 7.5, 7.8, 4.6, 2);
  ctx.roundRect(-51.3, 7.5, 7.8, 4.6, 2);
  ctx.fill();

  ctx.beginPath();
  ctx.ellipse(46.5, -0.5, 3, 2.2, -0.35, 0, 2 * Math.PI);
  ctx.fillStyle = '#fff4b8';
  ctx.fill();
  ctx.strokeStyle = '#b08d2a';
  ctx.lineWidth = 0.6;
  ctx.stroke();

  ctx.beginPath();
  ctx.roundRect(-50.6, -2.5, 3.2, 5.5, 1.2);
  ctx.fillStyle = '#e3262f';
  ctx.fill();

  ctx.restore();
}
