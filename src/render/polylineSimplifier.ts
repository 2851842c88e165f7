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
  let pending = false;
  let cone = false;
  /**
   * The numbers of the state, in a typed array rather than in variables of this closure. V8's optimising
   * compiler keeps a loop's number unboxed only when every use of it takes a raw number. Stored into a closure's
   * variable after the loop, or passed to a call that is not inlined, it is kept boxed instead, and each value the
   * loop gives it allocates a heap number. In a sampled heap profile of a tension slider on a 1,000-point path at
   * grain 64, that came to about 3 MB a frame, and the young-generation collections that followed added 5–12 ms to
   * about one frame in twenty. A store into a Float64Array takes the raw number.
   */
  const st = new Float64Array(ST_SIZE);

  /**
   * Takes the vertices samples[from], samples[from + 1] … up to the pair at `end` (x/y interleaved, `from`
   * and `end` even, both included). The whole pass is this one loop over the array with the state in
   * locals: no call per vertex (a call boxes its two numbers in V8 when it is not inlined), one square root
   * per vertex beyond the tolerance and none per vertex within it, no division. The vertex drawn is read
   * from the array again for the call, so that the locals are only ever used as numbers (see `st`).
   */
  function run(samples: Float64Array, from: number, end: number): void {
    const sink = target;
    const t = st[TOL]!;
    if (!(t > 0)) {
      for (let k = from; k <= end; k += 2) sink?.lineTo(samples[k]!, samples[k + 1]!);
      return;
    }
    const t2 = t * t;
    let pax = st[AX]!,
      pay = st[AY]!,
      /** Where the last vertex seen is in `samples`; -1: before `from`, at st[LX], st[LY]. */
      last = -1,
      hasCone = cone,
      prx = st[RX]!,
      pry = st[RY]!,
      pcx = st[CX]!,
      pcy = st[CY]!,
      far2 = st[FAR2]!;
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
        if (last < 0) {
          sink?.lineTo(st[LX]!, st[LY]!);
          pax = st[LX]!;
          pay = st[LY]!;
        } else {
          sink?.lineTo(samples[last]!, samples[last + 1]!);
          pax = samples[last]!;
          pay = samples[last + 1]!;
        }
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
      last = k;
    }
    st[AX] = pax;
    st[AY] = pay;
    if (last >= 0) {
      st[LX] = samples[last]!;
      st[LY] = samples[last + 1]!;
      pending = true;
    }
    cone = hasCone;
    st[RX] = prx;
    st[RY] = pry;
    st[CX] = pcx;
    st[CY] = pcy;
    st[FAR2] = far2;
  }

  const one = new Float64Array(2);
  return {
    begin(ctx, x, y, tolerance) {
      target = ctx;
      st[TOL] = tolerance;
      ctx.moveTo(x, y);
      st[AX] = x;
      st[AY] = y;
      pending = false;
      cone = false;
      st[FAR2] = 0;
    },
    point(x, y) {
      one[0] = x;
      one[1] = y;
      run(one, 0, 0);
    },
    run,
    end() {
      if (pending) target?.lineTo(st[LX]!, st[LY]!);
      pending = false;
    },
  };
}

/** Slots of a simplifier's state: tolerance, anchor, last vertex seen, the cone's bounds, farthest distance². */
const TOL = 0,
  AX = 1,
  AY = 2,
  LX = 3,
  LY = 4,
  RX = 5,
  RY = 6,
  CX = 7,
  CY = 8,
  FAR2 = 9,
  ST_SIZE = 10;
