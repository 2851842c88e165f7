/**
 * A motion profile: how the fraction of distance travelled grows with the fraction of time elapsed.
 * sine-pieces and parabolic follow Parent, Computer Animation, ch. 3 (k1 ≤ k2 and t1 ≤ t2 in [0, 1]).
 */
export type Profile =
  | { kind: 'uniform' }
  | { kind: 'accelerate' }
  | { kind: 'decelerate' }
  | { kind: 'ease-in-out' }
  | { kind: 'sine-pieces'; k1: number; k2: number }
  | { kind: 'parabolic'; t1: number; t2: number };

export type ProfileKind = Profile['kind'];

/** What happens at the end of the path. */
export type LoopMode = 'once' | 'loop' | 'ping-pong';
