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
  /** The next vertices: samples[from], samples[from + 1] … to the pair at `end` (x/y interleaved; both even, included). */
  run(samples: Float64Array, from: number, end: number): void;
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
  /**
   * The cone's bounds, counter-clockwise from r to l, as direction vectors of any positive length: they are
   * only used in the signs of cross products, which scaling leaves alone.
   */
  let rx = 0;
  let ry = 0;
  let cx = 0;
  let cy = 0;
  let farthest2 = 0;

  /**
   * Takes the vertices samples[from], samples[from + 1] … up to the pair at `end` (x/y interleaved, `from`
   * and `end` even, both included). The whole pass is this one loop over the array with the state in
   * locals: no call per vertex (a call boxes its two numbers in V8 when it is not inlined), one square root
   * per vertex beyond the tolerance and none per vertex within it, no division.
   */
  function run(samples: Float64Array, from: number, end: number): void {
    const sink = target;
    if (!(tol > 0)) {
      for (let k = from; k <= end; k += 2) sink?.lineTo(samples[k]!, samples[k + 1]!);
      return;
    }
    const t = tol;
    const t2 = tol2;
    let pax = ax,
      pay = ay,
      plx = lx,
      ply = ly,
      pend = pending,
      hasCone = cone,
      prx = rx,
      pry = ry,
      pcx = cx,
      pcy = cy,
      far2 = farthest2;
    for (let k = from; k <= end; k += 2) {
      const x = samples[k]!;
      const y = samples[k + 1]!;
      let dx = x - pax;
      let dy = y - pay;
      let d2 = dx * dx + dy * dy;
      // The path turning back, or leaving the cone: the straight run ends at the last vertex, which becomes
      // the anchor, and this vertex is taken again from there (where it is the first after the anchor, so
      // neither test can end the run again).
      if (d2 < far2 || (hasCone && d2 > t2 && (prx * dy - pry * dx < 0 || dx * pcy - dy * pcx < 0))) {
        sink?.lineTo(plx, ply);
        pax = plx;
        pay = ply;
        hasCone = false;
        far2 = 0;
        dx = x - pax;
        dy = y - pay;
        d2 = dx * dx + dy * dy;
      }
      if (d2 > t2) {
        // The direction turned by ±asin(tol/d), times d²: (dx·c ∓ dy·tol, ±dx·tol + dy·c), c = √(d² − tol²)
        // (which keeps its digits when d is near tol).
        const c = Math.sqrt(d2 - t2);
        const qlx = dx * c - dy * t;
        const qly = dx * t + dy * c;
        const qrx = dx * c + dy * t;
        const qry = dy * c - dx * t;
        if (!hasCone) {
          pcx = qlx;
          pcy = qly;
          prx = qrx;
          pry = qry;
          hasCone = true;
        } else {
          if (prx * qry - pry * qrx > 0) {
            prx = qrx;
            pry = qry;
          }
          if (qlx * pcy - qly * pcx > 0) {
            pcx = qlx;
            pcy = qly;
          }
        }
        far2 = d2;
      }
      plx = x;
      ply = y;
      pend = true;
    }
    ax = pax;
    ay = pay;
    lx = plx;
    ly = ply;
    pending = pend;
    cone = hasCone;
    rx = prx;
    ry = pry;
    cx = pcx;
    cy = pcy;
    farthest2 = far2;
  }

  const one = new Float64Array(2);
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
    point(x, y) {
      one[0] = x;
      one[1] = y;
      run(one, 0, 0);
    },
    run,
    end() {
      if (pending) target?.lineTo(lx, ly);
      pending = false;
    },
  };
}
