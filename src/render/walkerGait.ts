// The walker's gait as pure geometry: joint positions from the distance walked, so the feet plant on the
// ground and do not slide. Art units: the figure is 100 units tall, x ∈ forward, y down, origin at its
// centre; the ground is at y = GROUND_Y.

/** Ground line, art units below the centre. */
export const GROUND_Y = 50;
/** Hip to knee and knee to ankle, art units. */
export const THIGH = 23;
export const SHIN = 23;
/** Shoulder to elbow and elbow to wrist, art units. */
export const UPPER_ARM = 16;
export const FOREARM = 15;
/** Hip to shoulder, art units. */
export const TORSO = 30;
/** Distance covered by one full gait cycle (a step with each foot), art units. */
export const STRIDE = 64;
/** Highest lift of the swinging foot, art units. */
const LIFT = 9;
/** The stance leg keeps a slight knee bend: its hip-to-ankle distance, art units. */
const STANCE_REACH = 0.985 * (THIGH + SHIN);
const ARM_SWING = (26 * Math.PI) / 180;

/** Joint positions in art units; A is the near side, B the far side. */
export interface WalkerJoints {
  hipY: number;
  shoulderY: number;
  kneeAx: number;
  kneeAy: number;
  footAx: number;
  footAy: number;
  kneeBx: number;
  kneeBy: number;
  footBx: number;
  footBy: number;
  elbowAx: number;
  elbowAy: number;
  handAx: number;
  handAy: number;
  elbowBx: number;
  elbowBy: number;
  handBx: number;
  handBy: number;
}

/** A joints record to pass as `out` (one per sprite, reused every frame). */
export function createWalkerJoints(): WalkerJoints {
  return {
    hipY: 0,
    shoulderY: 0,
    kneeAx: 0,
    kneeAy: 0,
    footAx: 0,
    footAy: 0,
    kneeBx: 0,
    kneeBy: 0,
    footBx: 0,
    footBy: 0,
    elbowAx: 0,
    elbowAy: 0,
    handAx: 0,
    handAy: 0,
    elbowBx: 0,
    elbowBy: 0,
    handBx: 0,
    handBy: 0,
  };
}

/**
 * Gait phase ∈ [0, 1) after walking `distance` px with a stride of `stride` px (one full cycle). Phase
 * [0, ½) is the near foot's stance, [½, 1) its swing; the far foot runs half a cycle behind.
 */
export function walkerPhase(distance: number, stride: number): number {
  if (!(stride > 0) || !Number.isFinite(distance)) return 0;
  const p = (distance / stride) % 1;
  return p < 0 ? (p + 1) % 1 : p;
}

// Foot position relative to the hip (x) and lift above the ground, for a leg at phase p ∈ [0, 1).
// Stance: the hip moves forward STRIDE·p while the foot stays put, so the foot's offset falls linearly
// from +STRIDE/4 to −STRIDE/4 over the half cycle. Swing: an eased return with a sine-shaped lift.
function footX(p: number): number {
  if (p < 0.5) return STRIDE / 4 - STRIDE * p;
  const q = (p - 0.5) / 0.5;
  return -STRIDE / 4 + ((STRIDE / 2) * (1 - Math.cos(Math.PI * q))) / 2;
}

function footLift(p: number): number {
  return p < 0.5 ? 0 : LIFT * Math.sin(Math.PI * ((p - 0.5) / 0.5));
}

// Two-bone inverse kinematics: the knee (or elbow) of a limb from (ax, ay) to (bx, by) with bone lengths
// l1, l2, bent towards +x when `forward`, else towards −x. Writes [x, y] into `tmp`.
const tmp = new Float64Array(2);
function bend(ax: number, ay: number, bx: number, by: number, l1: number, l2: number, forward: boolean): void {
  const dx = bx - ax;
  const dy = by - ay;
  const d = Math.min(Math.max(Math.hypot(dx, dy), 1e-9), (l1 + l2) * (1 - 1e-12));
  const phi = Math.atan2(dy, dx);
  // Law of cosines for the angle at the root between the reach line and the first bone.
  const cosA = Math.min(1, Math.max(-1, (l1 * l1 + d * d - l2 * l2) / (2 * l1 * d)));
  const a = Math.acos(cosA);
  // y is down: the limb points down (phi ≈ π/2); turning towards +x decreases the angle.
  const t = forward ? phi - a : phi + a;
  tmp[0] = ax + l1 * Math.cos(t);
  tmp[1] = ay + l1 * Math.sin(t);
}

/**
 * The walker's joints at gait `phase` ∈ [0, 1): the hip height follows the planted leg (a natural bob),
 * feet on or above the ground, knees bending forwards, arms swinging against the legs.
 */
export function walkerJoints(phase: number, out: WalkerJoints = createWalkerJoints()): WalkerJoints {
  const pA = phase - Math.floor(phase);
  const pB = (pA + 0.5) % 1;
  const xA = footX(pA);
  const xB = footX(pB);
  const stanceX = pA < 0.5 ? xA : xB;
  const hipY = GROUND_Y - Math.sqrt(STANCE_REACH * STANCE_REACH - stanceX * stanceX);
  out.hipY = hipY;
  out.footAx = xA;
  out.footAy = GROUND_Y - footLift(pA);
  out.footBx = xB;
  out.footBy = GROUND_Y - footLift(pB);
  bend(0, hipY, out.footAx, out.footAy, THIGH, SHIN, true);
  out.kneeAx = tmp[0]!;
  out.kneeAy = tmp[1]!;
  bend(0, hipY, out.footBx, out.footBy, THIGH, SHIN, true);
  out.kneeBx = tmp[0]!;
  out.kneeBy = tmp[1]!;

  // Torso leans forward a little; each arm swings opposite to the leg on its side.
  const shoulderX = 2;
  const shoulderY = hipY - TORSO;
  out.shoulderY = shoulderY;
  const swingA = -ARM_SWING * (xA / (STRIDE / 4));
  const swingB = -ARM_SWING * (xB / (STRIDE / 4));
  armInto(out, true, shoulderX, shoulderY, swingA);
  armInto(out, false, shoulderX, shoulderY, swingB);
  return out;
}

// An arm hanging from the shoulder, swung by `swing` radians (positive = forwards), elbow bent forwards
// more when the arm swings forwards.
function armInto(out: WalkerJoints, near: boolean, sx: number, sy: number, swing: number): void {
  const ex = sx + UPPER_ARM * Math.sin(swing);
  const ey = sy + UPPER_ARM * Math.cos(swing);
  const fore = swing + 0.35 + 0.45 * Math.max(0, swing / ARM_SWING);
  const hx = ex + FOREARM * Math.sin(fore);
  const hy = ey + FOREARM * Math.cos(fore);
  if (near) {
    out.elbowAx = ex;
    out.elbowAy = ey;
    out.handAx = hx;
    out.handAy = hy;
  } else {
    out.elbowBx = ex;
    out.elbowBy = ey;
    out.handBx = hx;
    out.handBy = hy;
  }
}
