import type { PathSink } from './strokeRaster';

/**
 * Streams a polyline into a 2D context's path (or any PathSink), leaving out the vertices that lie within `tolerance` of the
 * segment drawn past them: the sleeve-fitting method of Zhao and Saalfeld ("Linear-time sleeve-fitting
 * polyline simplification algorithms", AutoCarto 13, 1997), one pass and no allocation. From the last
 * vertex drawn (the anchor), each later point P at distance d allows the directions within asin(tol/d) of
 * its own; their intersection is a cone, and the polyline may run straight from the anchor to any point
 * whose direction lies inside it. A point outside the cone, or nearer the anchor than one before it (the
 * path turning back), ends the straight run at the previous point. Every point left out is therefore
 * within `tolerance` of the drawn segment: at a quarter of a device pixel, the stroke covers the same pixels
 * up to anti-aliasing.
 */
export interface PolylineSimplifier {
  /**
   * Starts a subpath at (x, y) (moveTo) with the given tolerance, in the context's drawing units; at 0 every
   * vertex is drawn.
   */
  begin(ctx: PathSink, x: number, y: number, tolerance: number): void;
  /** The next vertex of the polyline. */
  point(x: number, y: number): void;
  /** Draws the pending segment to the last vertex (lineTo); begin starts the next subpath. */
  end(): void;
}

/** A simplifier with its own state; one can serve every subpath of a drawing, one after the other. */
export function createPolylineSimplifier(): PolylineSimplifier {
  let target: PathSink | null = null;
  let tol = 0;
  let tol2 = 0;
  let ax = 0;
  let ay = 0;
  /** The last vertex seen, not drawn yet when `pending`. */
  let lx = 0;
  let ly = 0;
  let pending = false;
  let cone = false;
  /** The cone's bounds as unit vectors, counter-clockwise from r to l. */
  let rx = 0;
  let ry = 0;
  let cx = 0;
  let cy = 0;
  let farthest2 = 0;

  function restart(): void {
    target?.lineTo(lx, ly);
    ax = lx;
    ay = ly;
    pending = false;
    cone = false;
    farthest2 = 0;
  }

  function point(x: number, y: number): void {
    if (!(tol > 0)) {
      target?.lineTo(x, y);
      return;
    }
    const dx = x - ax;
    const dy = y - ay;
    const d2 = dx * dx + dy * dy;
    if (d2 < farthest2) {
      restart();
      point(x, y);
      return;
    }
    if (d2 > tol2) {
      const d = Math.sqrt(d2);
      const ux = dx / d;
      const uy = dy / d;
      if (cone && (rx * uy - ry * ux < 0 || ux * cy - uy * cx < 0)) {
        restart();
        point(x, y);
        return;
      }
      // sin and cos of asin(tol/d); the cosine from d² − tol², which keeps its digits when d is near tol.
      const s = tol / d;
      const c = Math.sqrt(d2 - tol2) / d;
      // u turned by +asin(tol/d) (the left bound) and by −asin(tol/d) (the right one).
      const qlx = ux * c - uy * s;
      const qly = ux * s + uy * c;
      const qrx = ux * c + uy * s;
      const qry = uy * c - ux * s;
      if (!cone) {
        cx = qlx;
        cy = qly;
        rx = qrx;
        ry = qry;
        cone = true;
      } else {
        if (rx * qry - ry * qrx > 0) {
          rx = qrx;
          ry = qry;
        }
        if (qlx * cy - qly * cx > 0) {
          cx = qlx;
          cy = qly;
        }
      }
      farthest2 = d2;
    }
    lx = x;
    ly = y;
    pending = true;
  }

  return {
    begin(ctx, x, y, tolerance) {
      target = ctx;
      tol = tolerance;
      tol2 = tolerance * tolerance;
      ctx.moveTo(x, y);
      ax = x;
      ay = y;
      pending = false;
      cone = false;
      farthest2 = 0;
    },
    point,
    end() {
      if (pending) target?.lineTo(lx, ly);
      pending = false;
    },
  };
}
