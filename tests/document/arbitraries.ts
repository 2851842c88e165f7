// Seeded fast-check generators of documents, shared by the schema, share-link and autosave tests.
import fc from 'fast-check';
import type { Profile } from '../../src/motion/types';
import { LIMITS, type PathDocument, type Settings } from '../../src/document/types';

/** The one seed of the document property tests, so a failure replays. */
export const SEED = 20_261_213;

const coordinate = fc.double({ min: -1e9, max: 1e9, noNaN: true, noDefaultInfinity: true }).map((v) => v + 0);

const unitPair = fc
  .tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }))
  .map(([a, b]) => [Math.min(a, b) + 0, Math.max(a, b) + 0] as const);

export const profileArb: fc.Arbitrary<Profile> = fc.oneof(
  fc.constantFrom<Profile>(
    { kind: 'uniform' },
    { kind: 'accelerate' },
    { kind: 'decelerate' },
    { kind: 'ease-in-out' },
  ),
  unitPair.map(([k1, k2]): Profile => ({ kind: 'sine-pieces', k1, k2 })),
  unitPair.map(([t1, t2]): Profile => ({ kind: 'parabolic', t1, t2 })),
);

export const settingsArb: fc.Arbitrary<Settings> = fc.record({
  kind: fc.constantFrom('cardinal', 'blended-parabola', 'b-spline', 'bezier'),
  tension: fc.double({ min: LIMITS.tension.min, max: LIMITS.tension.max, noNaN: true }).map((v) => v + 0),
  ends: fc.constantFrom('reflect', 'duplicate', 'none'),
  closed: fc.boolean(),
  grain: fc.integer({ min: LIMITS.grain.min, max: LIMITS.grain.max }),
  density: fc.integer({ min: LIMITS.density.min, max: LIMITS.density.max }),
  showPolygon: fc.boolean(),
  showMarkers: fc.boolean(),
  showCurve: fc.boolean(),
  arcLength: fc.boolean(),
  arcMethod: fc.constantFrom('simpson', 'gauss', 'chords'),
  speed: fc.double({ min: LIMITS.speed.min, max: LIMITS.speed.max, noNaN: true }),
  profile: profileArb,
  loop: fc.constantFrom('once', 'loop', 'ping-pong'),
  sprite: fc.constantFrom('car', 'walker'),
});

/** Valid documents: up to `maxPoints` points anywhere in the accepted coordinate range. */
export function documentArb(maxPoints = 40): fc.Arbitrary<PathDocument> {
  return fc.record({
    points: fc.array(fc.record({ x: coordinate, y: coordinate }), { maxLength: maxPoints }),
    settings: settingsArb,
  });
}
