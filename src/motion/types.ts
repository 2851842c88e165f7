/** The profile kinds, in the order the panel offers them: the one list the clock, the schema and the panel use. */
export const PROFILE_KINDS = [
  'uniform',
  'accelerate',
  'decelerate',
  'ease-in-out',
  'sine-pieces',
  'parabolic',
] as const;
export type ProfileKind = (typeof PROFILE_KINDS)[number];

/** The profile kinds that carry two parameters (the others have none). */
export type ParameterisedKind = Extract<ProfileKind, 'sine-pieces' | 'parabolic'>;

/**
 * A motion profile: how the fraction of distance travelled grows with the fraction of time elapsed.
 * sine-pieces and parabolic follow Parent, Computer Animation, ch. 3 (k1 ≤ k2 and t1 ≤ t2 in [0, 1]).
 */
export type Profile =
  | { kind: Exclude<ProfileKind, ParameterisedKind> }
  | { kind: Extract<ProfileKind, 'sine-pieces'>; k1: number; k2: number }
  | { kind: Extract<ProfileKind, 'parabolic'>; t1: number; t2: number };

/**
 * How a heading is measured: 'math', counter-clockwise from +x with y up, as students learn angles;
 * 'screen', clockwise from +x with y down, as the canvas draws them (and as the animation computes them).
 */
export const HEADING_CONVENTIONS = ['math', 'screen'] as const;
export type HeadingConvention = (typeof HEADING_CONVENTIONS)[number];

/** What happens at the end of the path. */
export const LOOP_MODES = ['once', 'loop', 'ping-pong'] as const;
export type LoopMode = (typeof LOOP_MODES)[number];

/** The frame rates an export offers, frames per second. */
export const FRAME_RATES = [24, 30, 60] as const;
export type FrameRate = (typeof FRAME_RATES)[number];
