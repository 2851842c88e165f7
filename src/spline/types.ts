/** A point in world coordinates, px. */
export interface Point {
  readonly x: number;
  readonly y: number;
}

/** The curve kinds, in the order the panel offers them: the one list the math, the schema and the panel use. */
export const SPLINE_KINDS = ['cardinal', 'blended-parabola', 'b-spline', 'bezier'] as const;
export type SplineKind = (typeof SPLINE_KINDS)[number];

/** How an open windowed curve (cardinal, blended-parabola, b-spline) treats its ends. */
export const ENDS = ['reflect', 'duplicate', 'none'] as const;
export type Ends = (typeof ENDS)[number];

export interface SplineOptions {
  kind: SplineKind;
  /** τ, Cardinal only; default 0.5 (= Catmull-Rom). */
  tension?: number;
  /** Default false. */
  closed?: boolean;
  /** Open cardinal / blended-parabola / b-spline; default 'reflect'. */
  ends?: Ends;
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
