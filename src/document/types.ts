import type { Ends, Point, SplineKind } from '../spline/types';
import type { ArcMethod } from '../spline/parameterize';
import type { LoopMode, Profile } from '../motion/types';

/** The sprites that can drive the path, in the order the panel offers them. */
export const SPRITE_KINDS = ['car', 'walker'] as const;
export type SpriteKind = (typeof SPRITE_KINDS)[number];

/**
 * How the Heading readout measures a direction: 'math', counter-clockwise from +x with y up, as students
 * learn angles; 'screen', clockwise from +x with y down, as the canvas draws them.
 */
export const HEADING_CONVENTIONS = ['math', 'screen'] as const;
export type HeadingConvention = (typeof HEADING_CONVENTIONS)[number];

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
  readonly headingConvention: HeadingConvention;
}

/** The user's document: the control points (world px) and the settings. Immutable: edits make new ones. */
export interface PathDocument {
  readonly points: readonly Point[];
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
  /** Most control points a document may hold. */
  points: { max: 100_000 },
} as const;
