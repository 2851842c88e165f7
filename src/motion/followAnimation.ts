import type { AnimationState } from './animationState';
import { copyClock } from './clock';
import { setHidden, setPlaying } from './stepAnimation';

/**
 * Makes `follower` keep time with `leader`: the same clock (time fraction, direction, play or pause), the
 * same hidden state and the same shown state. Call it before a frame steps either state; stepped with the
 * same input, both clocks then advance by the same time, so a second sprite that drives the same path with
 * other motion settings (arc length off: equal steps of u) stays beside the first, in the same traversal.
 * Everything else about the follower — where it is, its heading, odometer and measured speed — is its own,
 * made by its own stepAnimation.
 */
export function followAnimation(leader: Readonly<AnimationState>, follower: AnimationState): void {
  if (follower.clock.playing !== leader.clock.playing) setPlaying(follower, leader.clock.playing);
  if (follower.hidden !== leader.hidden) setHidden(follower, leader.hidden);
  copyClock(leader.clock, follower.clock);
  follower.started = leader.started;
  follower.shown = leader.shown;
  // The same previous frame time: the step's dt is the leader's.
  follower.lastNow = leader.lastNow;
}

/**
 * Marks `follower` as starting to follow now (or again): its next step re-syncs to the path, counts the
 * move to the leader's place as a jump (no odometer, no measured speed across it) and takes the heading of
 * the path there rather than turning to it.
 */
export function startFollowing(follower: AnimationState): void {
  follower.pathVersion = -1;
  follower.headingValid = false;
}
