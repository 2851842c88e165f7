// Seeded fast-check generators of documents, shared by the schema, share-link and autosave tests.
import fc from 'fast-check';
import { LOOP_MODES, PROFILE_KINDS, type Profile } from '../../src/motion/types';
import {
  HEADING_CONVENTIONS,
  LIMITS,
  SPRITE_ANCHORS,
  SPRITE_KINDS,
  type ControlPoint,
  type PathDocument,
  type Settings,
} from '../../src/document/types';
import { ARC_METHODS } from '../../src/spline/parameterize';
import { ENDS, SPLINE_KINDS } from '../../src/spline/types';

/** The one seed of the document property tests, so a failure replays. */
export const SEED = 20_261_213;

const coordinate = fc.double({ min: -1e9, max: 1e9, noNaN: true, noDefaultInfinity: true }).map((v) => v + 0);

const unitPair = fc
  .tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }))
  .map(([a, b]) => [Math.min(a, b) + 0, Math.max(a, b) + 0] as const);

/** The profile kinds without parameters. */
const PLAIN_KINDS = PROFILE_KINDS.filter(
  (kind): kind is Exclude<Profile['kind'], 'sine-pieces' | 'parabolic'> =>
    kind !== 'sine-pieces' && kind !== 'parabolic',
);

export const profileArb: fc.Arbitrary<Profile> = fc.oneof(
  fc.constantFrom(...PLAIN_KINDS).map((kind): Profile => ({ kind })),
  unitPair.map(([k1, k2]): Profile => ({ kind: 'sine-pieces', k1, k2 })),
  unitPair.map(([t1, t2]): Profile => ({ kind: 'parabolic', t1, t2 })),
);

/** A Kochanek–Bartels value in [−1, 1]. */
const tcbValue = fc.double({ min: -1, max: 1, noNaN: true }).map((v) => v + 0);

/** A point's Kochanek–Bartels overrides: one to three of the values. */
const pointTcbArb = fc
  .record({ tension: tcbValue, continuity: tcbValue, bias: tcbValue }, { requiredKeys: [] })
  .filter((t) => Object.keys(t).length > 0);

/** A control point, now and then with overrides. */
const controlPointArb: fc.Arbitrary<ControlPoint> = fc
  .tuple(coordinate, coordinate, fc.option(pointTcbArb, { nil: undefined, freq: 4 }))
  .map(([x, y, tcb]) => (tcb === undefined ? { x, y } : { x, y, tcb }));

export const settingsArb: fc.Arbitrary<Settings> = fc.record({
  kind: fc.constantFrom(...SPLINE_KINDS),
  tension: fc.double({ min: LIMITS.tension.min, max: LIMITS.tension.max, noNaN: true }).map((v) => v + 0),
  ends: fc.constantFrom(...ENDS),
  closed: fc.boolean(),
  grain: fc.integer({ min: LIMITS.grain.min, max: LIMITS.grain.max }),
  density: fc.integer({ min: LIMITS.density.min, max: LIMITS.density.max }),
  showPolygon: fc.boolean(),
  showMarkers: fc.boolean(),
  showCurve: fc.boolean(),
  arcLength: fc.boolean(),
  arcMethod: fc.constantFrom(...ARC_METHODS),
  speed: fc.double({ min: LIMITS.speed.min, max: LIMITS.speed.max, noNaN: true }),
  profile: profileArb,
  loop: fc.constantFrom(...LOOP_MODES),
  sprite: fc.constantFrom(...SPRITE_KINDS),
  spriteAnchor: fc.constantFrom(...SPRITE_ANCHORS),
  alpha: fc.double({ min: 0, max: 1, noNaN: true }).map((v) => v + 0),
  kbTension: tcbValue,
  kbContinuity: tcbValue,
  kbBias: tcbValue,
  headingConvention: fc.constantFrom(...HEADING_CONVENTIONS),
});

/** Valid documents: up to `maxPoints` points anywhere in the accepted coordinate range. */
export function documentArb(maxPoints = 40): fc.Arbitrary<PathDocument> {
  return fc.record({
    points: fc.array(controlPointArb, { maxLength: maxPoints }),
    settings: settingsArb,
  });
}
