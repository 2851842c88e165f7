export { LOOP_MODES, PROFILE_KINDS, type LoopMode, type Profile, type ProfileKind } from './types';
export { distanceFraction, inverseDistanceFraction, validateProfile } from './distanceFraction';
export { createPlayback, durationFor, type Playback, type PlaybackOptions } from './playback';
export { updateHeading, wrapAngle, type HeadingOptions, type HeadingState } from './heading';
// The sprite's telemetry, position and plotted series (issue 5).
export { createTelemetry, type Telemetry, type TelemetryOptions } from './telemetry';
export { createPathPosition, pathPosition, type ArcLookup, type PathPosition } from './pathPosition';
export { motionSeries, type MotionSeries, type MotionSeriesInput } from './motionSeries';
