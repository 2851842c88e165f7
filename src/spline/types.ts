/** A point in world coordinates, px. */
export interface Point {
  readonly x: number;
  readonly y: number;
}

/** The curve kinds, in the order the panel offers them: the one list the math, the schema and the panel use. */
export const SPLINE_KINDS = [
  'cardinal',
  'blended-parabola',
  'b-spline',
  'bezier',
  'catmull-rom',
  'kochanek-bartels',
  'natural',
] as const;
export type SplineKind = (typeof SPLINE_KINDS)[number];

/** The kinds built by a module of their own, whose fills createSplineWith is given (KindFills). */
export const FILLED_KINDS = ['natural', 'kochanek-bartels', 'catmull-rom'] as const;

/** How the arc-length table is integrated (see ParameterizeOptions in arcMethods.ts). */
export const ARC_METHODS = ['simpson', 'gauss', 'chords'] as const;
export type ArcMethod = (typeof ARC_METHODS)[number];

/**
 * How an open windowed curve (cardinal, blended-parabola, b-spline, catmull-rom, kochanek-bartels) treats its
 * ends. The natural spline has its own end condition (zero second derivative) and ignores this.
 */
export const ENDS = ['reflect', 'duplicate', 'none'] as const;
export type Ends = (typeof ENDS)[number];

/**
 * Kochanek–Bartels parameters at a key, each ∈ [−1, 1], default 0. TCB tension T relates to Cardinal τ as
 * τ = (1 − T)/2 (T = C = B = 0 is Catmull-Rom); continuity C < 0 makes a corner, bias B > 0 leans the tangent
 * toward the incoming chord (overshoot), B < 0 toward the outgoing one.
 */
export interface Tcb {
  tension?: number;
  continuity?: number;
  bias?: number;
}

export interface SplineOptions {
  kind: SplineKind;
  /** τ, Cardinal only; default 0.5 (= Catmull-Rom). */
  tension?: number;
  /** Default false. */
  closed?: boolean;
  /** Open cardinal / blended-parabola / b-spline / catmull-rom / kochanek-bartels; default 'reflect'. */
  ends?: Ends;
  /**
   * Catmull-Rom knot exponent α ∈ [0, 1], default 0.5: knot intervals |Pᵢ₊₁ − Pᵢ|^α. 0 uniform (= cardinal
   * at τ = 0.5), 0.5 centripetal, 1 chordal.
   */
  alpha?: number;
  /** Kochanek–Bartels parameters of every point (each ∈ [−1, 1], default 0). */
  kb?: Tcb;
  /**
   * Kochanek–Bartels per point: entry i overrides `kb` at control point i where it gives a value;
   * undefined entries (and entries past the last point) change nothing.
   */
  tcb?: ReadonlyArray<Tcb | undefined>;
}

/**
 * A piecewise cubic curve. Segment i is P(u) = a·u³ + b·u² + c·u + d, u ∈ [0, 1].
 */
export interface Spline {
  readonly segmentCount: number;
  /**
   * Power-basis coefficients, 8 per segment: [ax, bx, cx, dx, ay, by, cy, dy] at offset 8·i.
   * Computed once by createSpline; read-only by contract.
   */
  readonly coefficients: Float64Array;
  /** The point at parameter u ∈ [0, 1] (clamped) of a segment. */
  point(segment: number, u: number): Point;
  /** The exact derivative dP/du at u ∈ [0, 1] (clamped) of a segment. */
  derivative(segment: number, u: number): Point;
}
