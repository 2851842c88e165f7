import type { Ends, Point, SplineKind } from '../spline/types';
import type { ArcMethod } from '../spline/arcMethods';
import type { HeadingConvention, LoopMode, Profile } from '../motion/types';

/** The sprites that can drive the path, in the order the panel offers them. */
export const SPRITE_KINDS = ['car', 'walker'] as const;
export type SpriteKind = (typeof SPRITE_KINDS)[number];

/**
 * Where the sprite stands relative to the path point it is at: on the path (wheels or feet on the line, the
 * body on the side the sprite's "up" is) or centred on it.
 */
export const SPRITE_ANCHORS = ['path', 'centre'] as const;
export type SpriteAnchor = (typeof SPRITE_ANCHORS)[number];

/**
 * Kochanek–Bartels overrides of one control point, each ∈ [−1, 1]; a missing one takes the curve's setting.
 * Kept on the point so inserting, deleting and undoing points keep them in step.
 */
export interface PointTcb {
  readonly tension?: number;
  readonly continuity?: number;
  readonly bias?: number;
}

/** A control point of the document, world px, with its optional Kochanek–Bartels overrides. */
export interface ControlPoint extends Point {
  readonly tcb?: PointTcb;
}

export { HEADING_CONVENTIONS, type HeadingConvention } from '../motion/types';

/** Every user setting that the document saves, exports and undoes. */
export interface Settings {
  readonly kind: SplineKind;
  /** Cardinal tension τ ∈ [0, 2]. */
  readonly tension: number;
  readonly ends: Ends;
  readonly closed: boolean;
  /** Samples per segment, integer ∈ [1, 256]. */
  readonly grain: number;
  /** Markers per segment, integer ∈ [0, 64]. */
  readonly density: number;
  readonly showPolygon: boolean;
  readonly showMarkers: boolean;
  readonly showCurve: boolean;
  /** Arc-length parameterisation on (true) or motion uniform in the spline parameter (false). */
  readonly arcLength: boolean;
  readonly arcMethod: ArcMethod;
  /** Target speed, px/s, > 0: the average over one traversal. */
  readonly speed: number;
  readonly profile: Profile;
  readonly loop: LoopMode;
  readonly sprite: SpriteKind;
  readonly spriteAnchor: SpriteAnchor;
  /** Catmull-Rom (α) knot exponent α ∈ [0, 1]: 0 uniform, 0.5 centripetal, 1 chordal. */
  readonly alpha: number;
  /** Kochanek–Bartels tension T ∈ [−1, 1] (τ = (1 − T)/2), continuity C and bias B of every point. */
  readonly kbTension: number;
  readonly kbContinuity: number;
  readonly kbBias: number;
  readonly headingConvention: HeadingConvention;
}

/** The user's document: the control points (world px) and the settings. Immutable: edits make new ones. */
export interface PathDocument {
  readonly points: readonly ControlPoint[];
  readonly settings: Settings;
}

export const DEFAULT_SETTINGS: Settings = {
  kind: 'cardinal',
  tension: 0.5,
  ends: 'reflect',
  closed: false,
  grain: 16,
  density: 4,
  showPolygon: true,
  showMarkers: true,
  showCurve: true,
  arcLength: true,
  arcMethod: 'gauss',
  speed: 200,
  profile: { kind: 'uniform' },
  loop: 'loop',
  sprite: 'car',
  spriteAnchor: 'path',
  alpha: 0.5,
  kbTension: 0,
  kbContinuity: 0,
  kbBias: 0,
  headingConvention: 'math',
};

export const EMPTY_DOCUMENT: PathDocument = { points: [], settings: DEFAULT_SETTINGS };

/**
 * Allowed ranges of the numeric settings (see checkNumber.ts), shared by the panel's inputs, the edits and
 * the schema validator. `step` is the panel's input and slider step.
 */
export const LIMITS = {
  tension: { min: 0, max: 2, step: 0.05, integer: false },
  grain: { min: 1, max: 256, step: 1, integer: true },
  density: { min: 0, max: 64, step: 1, integer: true },
  speed: { min: 1, max: 5000, step: 1, integer: false, unit: 'px/s' },
  /** k1, k2 (sine pieces) and t1, t2 (parabolic): time fractions of a motion profile. */
  profileFraction: { min: 0, max: 1, step: 0.05, integer: false },
  alpha: { min: 0, max: 1, step: 0.05, integer: false },
  kbTension: { min: -1, max: 1, step: 0.05, integer: false },
  kbContinuity: { min: -1, max: 1, step: 0.05, integer: false },
  kbBias: { min: -1, max: 1, step: 0.05, integer: false },
  /** A point's own Kochanek–Bartels tension, continuity or bias. */
  pointTcb: { min: -1, max: 1, step: 0.05, integer: false },
  /** Most control points a document may hold. */
  points: { max: 100_000 },
} as const;
