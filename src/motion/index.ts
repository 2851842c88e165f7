export {
  HEADING_CONVENTIONS,
  LOOP_MODES,
  PROFILE_KINDS,
  type HeadingConvention,
  type LoopMode,
  type ParameterisedKind,
  type Profile,
  type ProfileKind,
  FRAME_RATES,
  type FrameRate,
} from './types';
export { distanceFraction, inverseDistanceFraction, validateProfile } from './distanceFraction';
export { createPlayback, durationFor, type ClockState, type Playback, type PlaybackOptions } from './clock';
export { headingIn, updateHeading, wrapAngle, type HeadingOptions, type HeadingState } from './heading';
// The sprite's telemetry, position and plotted series.
export { createTelemetry, type Telemetry, type TelemetryOptions, type TelemetryState } from './telemetry';
export { createPathPosition, pathPosition, type PathPosition, type SplineParameter } from './pathPosition';
export { motionSeries, type MotionSeries, type MotionSeriesInput } from './motionSeries';
export { copyAnimationState, createAnimationState, type AnimationState, type SpritePose } from './animationState';
export {
  isAnimating,
  restartAnimation,
  setHidden,
  setPlaying,
  stepAnimation,
  type DrivenPath,
  type MotionSettings,
  type StepInput,
} from './stepAnimation';
export { plotTimeFraction } from './plotTimeFraction';
export { followAnimation, startFollowing } from './followAnimation';
export {
  createTraversal,
  sampleTraversal,
  traversalDuration,
  traversalFrameCount,
  type Traversal,
  type TraversalSamples,
} from './traversal';
