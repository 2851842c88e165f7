// The panel's view of the animation: the Play button, the sprite's readouts and the motion plots, written
// each frame from the animation state (and only what changed reaches the DOM).
import { distanceFraction, motionSeries, type AnimationState, type DrivenPath, type MotionSettings } from '../motion';
import type { HeadingConvention } from '../document';
import { headingIn } from '../motion';
import type { Panel, Readouts } from './panelTypes';
import type { Plots } from './plots';

/** Writes an animation state into the panel and the plots. */
export interface AnimationView {
  /** Shows `state` (after a step) for the path and settings it was stepped with. */
  show(state: Readonly<AnimationState>, path: DrivenPath, settings: ViewSettings): void;
}

/** The settings the view reads: the motion's, and the convention the Heading readout uses (default math). */
export type ViewSettings = MotionSettings & { readonly headingConvention?: HeadingConvention };

/** The readouts while no sprite shows. */
const IDLE_READOUTS: Partial<Readouts> = { distance: 0, speed: 0 };

export function createAnimationView(panel: Panel, plots: Plots | undefined): AnimationView {
  /** The readouts written each frame: one record, reused. */
  const readouts: Partial<Readouts> = { distance: 0, speed: 0, heading: 0, mirrored: false };
  let motionVersion = -1;
  return {
    show(state, path, settings) {
      panel.setPlaying(state.clock.playing);
      if (plots && state.motionVersion !== motionVersion) {
        motionVersion = state.motionVersion;
        const profile = settings.profile;
        plots.setSeries(
          motionSeries({
            arc: path.arc,
            spline: path.spline,
            arcLength: settings.arcLength,
            speed: settings.speed,
            fraction: (u) => distanceFraction(profile, u),
          }),
        );
      }
      if (!state.visible) {
        panel.setReadouts(IDLE_READOUTS);
        return;
      }
      readouts.distance = state.position.distance;
      readouts.speed = state.measuredSpeed;
      readouts.heading = headingIn(settings.headingConvention, state.headingDeg);
      readouts.mirrored = state.pose.mirrored;
      panel.setReadouts(readouts);
      plots?.setTime(state.plotTime);
    },
  };
}
