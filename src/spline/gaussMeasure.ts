import * as polygon from './controlPolygonLength';
import type { Measure, MeasuredTable } from './measure';
import * as integral from './speedIntegral';
import * as zeros from './speedZeros';
import * as rule from './subintervalRule';
import * as taylor from './taylorStep';

// Bound once at load: see speedIntegral.ts on why hot paths do not call through an imported name.
const { controlPolygonLength } = polygon;
const { speedIntegral, speedIntegrals } = integral;
const { speedZeros } = zeros;
const { subintervalIntegral, subintervalNodes } = rule;
const { taylorStepIo } = taylor;
/** The numbers passed to and from entryNewton and taylorStepIo, which V8 does not inline: see taylorStepIo. */
const io = new Float64Array(3);

/**
 * Table entries per segment for the exact methods. Shorter entries make the s → u inversion cheaper (its
 * quintic guess closer, so that one integral and one Taylor step usually suffice) but the table dearer: on the
 * benchmark's 1,000-point paths, 4 instead of 2 made at(s) about 5% (random walk) to 27% (screen points)
 * faster and parameterize about 15% (screen points) to 60–67% (walk) slower, interleaved in one process; both
 * stay inside their targets.
 */
const SUBDIVISIONS = 4;
/** Per segment, the complex zeros of P′ (Re z₁, Im z₁, Re z₂, Im z₂; see speedZeros) for speedIntegral. */
const ZEROS = 4;
/**
 * Values kept per segment: the zeros, then the speed |P′| at the SUBDIVISIONS + 1 entry nodes u = k / per, the
 * end slopes of each entry's first guess in entryNewton (a square root each, otherwise taken on every call).
 */
const DATA = ZEROS + SUBDIVISIONS + 1;
/**
 * Gauss rules kept per entry (see entryIntegral), each a node count from subintervalNodes chosen on first use
 * (0: not yet; NO_RULE: none fits, integrate with speedIntegral): for the dyadic pieces of the entry down to
 * LEVELS − 1 halvings: the whole entry first, then its two halves, then its four quarters. An
 * integral takes the rule of the smallest dyadic piece that holds it: the shorter the interval, the fewer
 * nodes its bound needs, and the integrals of an inversion are short (from the nearer end of the entry, then
 * corrections).
 */
const LEVELS = 3;
const RULES = (1 << LEVELS) - 1;
const NO_RULE = 255;
/** Newton stops when the arc-distance residual is below this fraction of the entry's length. */
const NEWTON_TOLERANCE = 1e-12;
const NEWTON_MAX_STEPS = 60;

/**
 * 'gauss': each entry by speedIntegral's adaptive Gauss–Legendre rule, whose order and bisections come from a
 * proven error bound, within the tolerance relative to the segment's control polygon.
 */
function measureGauss(table: MeasuredTable, segment: number): void {
  const { coefficients: c, per } = table;
  const o = 8 * segment;
  speedZeros(c, o, table.segmentData, DATA * segment);
  nodeSpeeds(table, segment);
  const tolerance = table.tolerance * controlPolygonLength(c, o);
  speedIntegrals(c, o, table.segmentData, DATA * segment, 0, 1, per, tolerance, table.lengths, segment * per);
}

/** Stores the speed at the segment's entry nodes (see DATA), for any table that inverts with entryNewton. */
export function nodeSpeeds(table: MeasuredTable, segment: number): void {
  const { coefficients: c, per, segmentData } = table;
  const o = 8 * segment;
  const px2 = 3 * c[o]!;
  const px1 = 2 * c[o + 1]!;
  const px0 = c[o + 2]!;
  const py2 = 3 * c[o + 4]!;
  const py1 = 2 * c[o + 5]!;
  const py0 = c[o + 6]!;
  const at = DATA * segment + ZEROS;
  for (let k = 0; k <= per; k++) {
    const u = k / per;
    const dx = (px2 * u + px1) * u + px0;
    const dy = (py2 * u + py1) * u + py0;
    segmentData[at + k] = Math.sqrt(dx * dx + dy * dy);
  }
}

/**
 * ∫ from a to b of |P′(u)| du, both in table entry `entry` (its index in the table), within the table's
 * tolerance times the entry's length: by the stored rule of the smallest dyadic piece of the entry that holds
 * [a, b] (see RULES); by speedIntegral where no rule fits. Small enough for V8 to inline into its callers (a
 * call that is not inlined passes every number as a heap-allocated box): the rule is chosen in pieceRule.
 */
export function entryIntegral(table: MeasuredTable, entry: number, a: number, b: number): number {
  const { per } = table;
  const segment = (entry / per) | 0;
  const k = entry - segment * per;
  // The piece in units of the entry, x ≤ y in [0, 1].
  const slot = RULES * entry + dyadicPiece((a < b ? a : b) * per - k, (a < b ? b : a) * per - k);
  let nodes = table.entryRules[slot]!;
  if (nodes === 0) nodes = pieceRule(table, entry, slot);
  const c = table.coefficients;
  const o = 8 * segment;
  if (nodes !== NO_RULE) {
    return subintervalIntegral(
      3 * c[o]!,
      2 * c[o + 1]!,
      c[o + 2]!,
      3 * c[o + 4]!,
      2 * c[o + 5]!,
      c[o + 6]!,
      a,
      b,
      nodes,
    );
  }
  const tolerance = table.tolerance * table.lengths[entry]!;
  return speedIntegral(c, o, table.segmentData, DATA * segment, a, b, tolerance);
}

/**
 * The smallest dyadic piece of an entry (see RULES) that holds [x, y], both in units of the entry (0 ≤ x ≤ y ≤
 * 1, up to rounding), looking down to LEVELS − 1 halvings: its index among the entry's rules, parts − 1 + i for
 * piece i of `parts` (0 the whole entry, 1 and 2 its halves, 3 to 6 its quarters).
 */
export function dyadicPiece(x: number, y: number): number {
  for (let parts = 1 << (LEVELS - 1); parts > 1; parts >>= 1) {
    let i = Math.floor(x * parts);
    if (i > parts - 1) i = parts - 1;
    else if (i < 0) i = 0;
    if (y * parts <= i + 1) return parts - 1 + i;
  }
  return 0;
}

/** Chooses and stores the rule of the entry's dyadic piece at `slot` (see RULES): its node count, or NO_RULE. */
function pieceRule(table: MeasuredTable, entry: number, slot: number): number {
  const { per } = table;
  const segment = (entry / per) | 0;
  const k = entry - segment * per;
  const piece = slot - RULES * entry;
  let parts = 1;
  while (2 * parts - 1 <= piece) parts *= 2;
  const i = piece - (parts - 1);
  const from = (k + i / parts) / per;
  const to = (k + (i + 1) / parts) / per;
  const tolerance = table.tolerance * table.lengths[entry]!;
  const z = DATA * segment;
  const nodes = subintervalNodes(table.coefficients, 8 * segment, table.segmentData, z, from, to, tolerance) || NO_RULE;
  table.entryRules[slot] = nodes;
  return nodes;
}

/** ∫ from u0 to v of |P′(u)| du by the bounded Gauss rule, within the table's tolerance relative to `sub`. */
function gaussPartial(table: MeasuredTable, segment: number, u0: number, v: number): number {
  return entryIntegral(table, segment * table.per + Math.round(u0 * table.per), u0, v);
}

/** Newton on the arc distance inside the whole entry: see newtonBetween. */
function newtonInvert(table: MeasuredTable, segment: number, u0: number, _u1: number, r: number): number {
  io[0] = r;
  io[1] = u0;
  io[2] = 0;
  entryNewton(table, segment * table.per + Math.round(u0 * table.per));
  return io[0];
}

/** Newton on the arc distance from a known point of the entry: see entryNewton. */
function newtonBetween(
  table: MeasuredTable,
  segment: number,
  u0: number,
  _u1: number,
  r: number,
  _sub: number,
  ua: number,
  ra: number,
): number {
  io[0] = r;
  io[1] = ua;
  io[2] = ra;
  entryNewton(table, segment * table.per + Math.round(u0 * table.per));
  return io[0];
}

/**
 * Integrals taken by the inversions (entryNewton) since the module loaded: the cost figure of an at(s) call,
 * one integral per call when the first guess and the Taylor step do their work, none for a short step along
 * a sweep. `npm run bench` prints it per call; the tests hold the inversions to it.
 */
let inversionIntegrals = 0;

/** The number of integrals the inversions have taken so far (see inversionIntegrals). */
export function inversionIntegralCount(): number {
  return inversionIntegrals;
}

/** Steps start from a known end when the target is within this fraction of the span from it. */
const NEAR_END = 0.05;

/**
 * Newton's first guess at the u ∈ [ua, u1] of table entry `entry` (its index in the table, [u0, u1] in its
 * segment) at arc distance r from u0, where ua's distance ra ≤ r is known: ua or u1 when r is within NEAR_END
 * of the span [ra, length] from either; else the quintic Hermite interpolant of u(r) on [ua, u1], whose end
 * derivatives match du/dr = 1/|P′| and d²u/dr² = −(P′·P″)/|P′|⁴; the cubic with the slopes alone where the
 * quintic leaves (0, 1); the chord where the slopes fail Fritsch and Carlson's monotonicity condition (both
 * ≤ 3 in units of the chord; SIAM J. Numer. Anal. 17(2), 1980).
 */
export function newtonStart(table: MeasuredTable, entry: number, r: number, ua: number, ra: number): number {
  const { coefficients: c, segmentData, per } = table;
  const segment = (entry / per) | 0;
  const k = entry - segment * per;
  const u1 = (k + 1) / per;
  const sub = table.lengths[entry]!;
  const span = sub - ra;
  const t = span > 0 ? (r - ra) / span : 0;
  if (t <= NEAR_END) return ua;
  if (t >= 1 - NEAR_END) return u1;
  const o = 8 * segment;
  // P′(u) = (p2·u + p1)·u + p0 per coordinate; P″ = 2·p2·u + p1.
  const px2 = 3 * c[o]!;
  const px1 = 2 * c[o + 1]!;
  const px0 = c[o + 2]!;
  const py2 = 3 * c[o + 4]!;
  const py1 = 2 * c[o + 5]!;
  const py0 = c[o + 6]!;
  const w = u1 - ua;
  const ax = (px2 * ua + px1) * ua + px0;
  const ay = (py2 * ua + py1) * ua + py0;
  const bx = (px2 * u1 + px1) * u1 + px0;
  const by = (py2 * u1 + py1) * u1 + py0;
  // Slopes of h(t) = (u − ua)/w at t = 0 and 1: span / (w · speed), the speeds at the nodes stored.
  const va2 = ax * ax + ay * ay;
  const vb2 = bx * bx + by * by;
  const speeds = DATA * segment + ZEROS + k;
  const m0 = span / (w * (ua === k / per ? segmentData[speeds]! : Math.sqrt(va2)));
  const m1 = span / (w * segmentData[speeds + 1]!);
  if (!(m0 <= 3 && m1 <= 3)) return ua + w * t;
  const t1 = 1 - t;
  // Quintic Hermite: also matching d²u/dr² = −(P′·P″)/|P′|⁴ at both ends, in units of the chord.
  const k0 = ((-(span * span) / w) * (ax * (2 * px2 * ua + px1) + ay * (2 * py2 * ua + py1))) / (va2 * va2);
  const k1 = ((-(span * span) / w) * (bx * (2 * px2 * u1 + px1) + by * (2 * py2 * u1 + py1))) / (vb2 * vb2);
  const tt = t * t;
  const t13 = t1 * t1 * t1;
  const h =
    tt * t * (10 - 15 * t + 6 * tt) +
    m0 * t * t13 * (1 + 3 * t) +
    0.5 * k0 * tt * t13 -
    m1 * tt * t * t1 * (4 - 3 * t) +
    0.5 * k1 * tt * t * t1 * t1;
  if (h > 0 && h < 1) return ua + w * h;
  return ua + w * (t * t * (3 - 2 * t) + t * t1 * (m0 * t1 - m1 * t));
}

/**
 * The u ∈ [ua, u1] at arc distance r from u0, where ua's distance ra ≤ r is known: Newton's method on the arc
 * distance, safeguarded by bisection, whose last step is a bounded Taylor step (taylorStep) that needs no
 * integral. It starts from newtonStart's guess, whose distance is integrated from the nearer end of
 * [ua, u1] (entryIntegral). From each point whose distance is known, taylorStep solves for the rest on the Taylor
 * polynomial of s; when its remainder bound is within the Newton tolerance the answer is taken without
 * measuring it, usually after one integral per call, none for a short step along a sweep. Otherwise the
 * second-order step (Newton's with the curvature term) is taken and only its own correction integrated.
 * Reads r, ua and ra from io[0], io[1] and io[2] and writes the u found to io[0] (see taylorStepIo on why).
 */
function entryNewton(table: MeasuredTable, entry: number): void {
  const r = io[0]!;
  const ua = io[1]!;
  const ra = io[2]!;
  const { coefficients: c, segmentData, per } = table;
  const segment = (entry / per) | 0;
  const k = entry - segment * per;
  const u1 = (k + 1) / per;
  const sub = table.lengths[entry]!;
  const o = 8 * segment;
  const z = DATA * segment;
  // P′(u) = (p2·u + p1)·u + p0 per coordinate; P″ = 2·p2·u + p1.
  const px2 = 3 * c[o]!;
  const px1 = 2 * c[o + 1]!;
  const px0 = c[o + 2]!;
  const py2 = 3 * c[o + 4]!;
  const py1 = 2 * c[o + 5]!;
  const py0 = c[o + 6]!;
  const eps = NEWTON_TOLERANCE * sub;
  let u = newtonStart(table, entry, r, ua, ra);
  // Its distance, integrated from the nearer end of [ua, u1].
  let f: number;
  if (u === ua) f = ra;
  else if (u === u1) f = sub;
  else {
    f = u - ua <= u1 - u ? ra + entryIntegral(table, entry, ua, u) : sub - entryIntegral(table, entry, u, u1);
    inversionIntegrals++;
  }
  let lo = ua;
  let hi = u1;
  for (let step = 0; step < NEWTON_MAX_STEPS; step++) {
    const g = f - r;
    if (Math.abs(g) <= eps) break;
    if (g > 0) hi = u;
    else lo = u;
    if (hi - lo <= 4 * Number.EPSILON) break;
    io[0] = u;
    io[1] = -g;
    io[2] = eps;
    taylorStepIo(c, o, segmentData, z, io);
    const taylor = u + io[0];
    if (taylor >= lo && taylor <= hi) {
      io[0] = taylor;
      return;
    }
    const dx = (px2 * u + px1) * u + px0;
    const dy = (py2 * u + py1) * u + py0;
    const ex = 2 * px2 * u + px1;
    const ey = 2 * py2 * u + py1;
    const v = Math.sqrt(dx * dx + dy * dy);
    // δ of ½·s″·δ² + v·δ + g = 0 nearest 0, in the form without cancellation; Newton's where it has none.
    const disc = v * v - (2 * g * (dx * ex + dy * ey)) / v;
    const delta = disc >= 0 ? (-2 * g) / (v + Math.sqrt(disc)) : -g / v;
    // At zero speed (a cusp) the step is infinite or NaN and fails the bracket test: bisect.
    let next = u + delta;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    f += entryIntegral(table, entry, u, next);
    inversionIntegrals++;
    u = next;
  }
  io[0] = u;
}

/** The 'gauss' method; its partial and invert serve every exact method. */
export const GAUSS_MEASURE: Measure = {
  entries: () => SUBDIVISIONS,
  segmentDataSize: DATA,
  rulesPerEntry: RULES,
  measureSegment: measureGauss,
  partial: gaussPartial,
  invert: newtonInvert,
  invertFrom: newtonBetween,
};
