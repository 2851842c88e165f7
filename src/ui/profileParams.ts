// The parameters of the two piecewise motion profiles: k1, k2 (sine pieces) and t1, t2 (parabolic),
// time fractions in [0, 1] with low ≤ high. Both fields are checked together; the pair is committed only
// when both are valid and in order.
import { LIMITS, type NumberSpec } from '../document';
import { PROFILE_KINDS, type Profile, type ProfileKind } from '../motion/types';
import { el, hint, numberControl, type NumberControl } from './controls';
import type { FieldErrors } from './fieldErrors';
import { orderMessage, validateNumber } from './validateNumber';

/** The profiles with a pair of parameters. */
type PairProfile = Extract<Profile, { k1: number } | { t1: number }>;
/** The profile kinds with a pair of parameters: sine-pieces and parabolic. */
export type PairKind = PairProfile['kind'];
/** The profile kinds without parameters. */
export type PlainKind = Exclude<ProfileKind, PairKind>;

export interface ParamPair {
  readonly kind: PairKind;
  readonly low: NumberControl;
  readonly high: NumberControl;
  /** The row holding both fields; hidden unless its profile is chosen. */
  readonly row: HTMLDivElement;
  /** The last values used (or shown), restored when the user picks this profile again. */
  memory: [number, number];
  /** The profile with these parameters. */
  profile(low: number, high: number): Profile;
  /** The parameters of `p` when it is this kind, else undefined. */
  values(p: Profile): [number, number] | undefined;
}

const RANGE = LIMITS.profileFraction;
const DEFAULTS: [number, number] = [0.25, 0.75];

/** What each pair shows and how it maps to its profile. */
interface PairSpec {
  readonly names: readonly [string, string];
  readonly hints: readonly [string, string];
  readonly profile: (low: number, high: number) => Profile;
  readonly values: (p: Profile) => [number, number] | undefined;
}

const PAIRS: Readonly<Record<PairKind, PairSpec>> = {
  'sine-pieces': {
    names: ['k1', 'k2'],
    hints: ['Where the sine ease-in ends (time fraction).', 'Where the ease-out starts.'],
    profile: (k1, k2) => ({ kind: 'sine-pieces', k1, k2 }),
    values: (p) => (p.kind === 'sine-pieces' ? [p.k1, p.k2] : undefined),
  },
  parabolic: {
    names: ['t1', 't2'],
    hints: ['Where constant acceleration ends (time fraction).', 'Where deceleration starts.'],
    profile: (t1, t2) => ({ kind: 'parabolic', t1, t2 }),
    values: (p) => (p.kind === 'parabolic' ? [p.t1, p.t2] : undefined),
  },
};

/** True for the profile kinds with a pair of parameters. */
export function isPairKind(kind: ProfileKind): kind is PairKind {
  return Object.hasOwn(PAIRS, kind);
}

function build(kind: PairKind, { names, hints, profile, values }: PairSpec): ParamPair {
  const low = numberControl({ label: names[0], ...RANGE });
  const high = numberControl({ label: names[1], ...RANGE });
  low.row.append(hint(low.input, hints[0]));
  high.row.append(hint(high.input, hints[1]));
  const row = el('div', 'pl-params');
  row.append(low.row, high.row);
  row.hidden = true;
  return { kind, low, high, row, memory: [...DEFAULTS], profile, values };
}

/** Builds both pairs (hidden until their profile is chosen), in PROFILE_KINDS order. */
export function createParamPairs(): readonly ParamPair[] {
  return PROFILE_KINDS.filter(isPairKind).map((kind) => build(kind, PAIRS[kind]));
}

function spec(input: HTMLInputElement): NumberSpec {
  return { label: input.labels?.[0]?.textContent ?? 'Value', ...RANGE };
}

/**
 * Checks both fields of `pair` after `edited` changed; marks what is wrong in `errors`.
 * Returns the profile to commit, or undefined when the fields are not a valid, ordered pair.
 */
export function readPair(pair: ParamPair, edited: HTMLInputElement, errors: FieldErrors): Profile | undefined {
  const { low, high } = pair;
  const lo = validateNumber(low.input.value, spec(low.input), low.input.validity.badInput);
  const hi = validateNumber(high.input.value, spec(high.input), high.input.validity.badInput);
  if (lo.ok) errors.clear(low.input);
  if (hi.ok) errors.clear(high.input);
  // The edited field's message goes last, so it is the one shown.
  const order = edited === low.input ? [hi, lo] : [lo, hi];
  const inputs = edited === low.input ? [high.input, low.input] : [low.input, high.input];
  order.forEach((r, i) => {
    if (!r.ok) errors.set(inputs[i]!, r.message);
  });
  if (!lo.ok || !hi.ok) return undefined;
  const wrong = orderMessage(spec(low.input).label, lo.value, spec(high.input).label, hi.value);
  if (wrong) {
    errors.set(edited, wrong);
    return undefined;
  }
  pair.memory = [lo.value, hi.value];
  return pair.profile(lo.value, hi.value);
}
