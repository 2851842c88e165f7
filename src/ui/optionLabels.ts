// The text of each option in the panel's selects, one record per list. The options come from the lists
// themselves (SPLINE_KINDS, ENDS, ...), in their order; a `Record` over each list's type makes a new kind
// without a label a type error.
import type { SpriteAnchor, SpriteKind } from '../document';
import type { LoopMode, ProfileKind } from '../motion/types';
import type { ArcMethod } from '../spline/arcMethods';
import type { Ends, SplineKind } from '../spline/types';

export const SPLINE_KIND_LABELS: Readonly<Record<SplineKind, string>> = {
  cardinal: 'Cardinal',
  'blended-parabola': 'Blended Parabolas',
  'b-spline': 'B-spline (uniform cubic)',
  bezier: 'Bézier',
  'catmull-rom': 'Catmull-Rom (α)',
  'kochanek-bartels': 'Kochanek–Bartels',
  natural: 'Natural cubic',
};

export const END_LABELS: Readonly<Record<Ends, string>> = {
  reflect: 'Reflect',
  duplicate: 'Duplicate',
  none: 'None',
};

export const ARC_METHOD_LABELS: Readonly<Record<ArcMethod, string>> = {
  simpson: 'Simpson',
  gauss: 'Gauss–Legendre',
  chords: 'Chords',
};

export const PROFILE_KIND_LABELS: Readonly<Record<ProfileKind, string>> = {
  uniform: 'Uniform',
  accelerate: 'Accelerate',
  decelerate: 'Decelerate',
  'ease-in-out': 'Ease in–out',
  'sine-pieces': 'Sine pieces',
  parabolic: 'Parabolic',
};

export const LOOP_MODE_LABELS: Readonly<Record<LoopMode, string>> = {
  once: 'Once',
  loop: 'Loop',
  'ping-pong': 'Ping-pong',
};

export const SPRITE_KIND_LABELS: Readonly<Record<SpriteKind, string>> = {
  car: 'Car',
  walker: 'Walker',
};

export const SPRITE_ANCHOR_LABELS: Readonly<Record<SpriteAnchor, string>> = {
  path: 'On the path',
  centre: 'Centred',
};
