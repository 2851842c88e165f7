/** The contract between the control panel (src/ui/panel.ts) and the wiring in src/main.ts. */
import type { Settings } from '../document';
import type { createPointTcbGroup } from './pointTcbGroup';

/** What the panel asks the app to do beyond editing the document (which it does through the store). */
export interface PanelActions {
  /** Play when paused, pause when playing. */
  togglePlay(): void;
  /** Back to the start of the path. */
  restart(): void;
  /** Frame the whole path in the canvas. */
  fit(): void;
  /** The selected control point's index, or null. */
  selectedPoint(): number | null;
  /** Selects control point `index` on the canvas. */
  selectPoint(index: number): void;
  /**
   * Null when the settings of `patch` can be committed at once, else what they wait for first (the code of
   * a curve kind or arc-length method loaded after the first frame), resolving to whether it has loaded
   * (false: the choice is dropped, and the controls show the document again). Absent: always at once.
   */
  settingsReady?(patch: Partial<Settings>): Promise<boolean> | null;
}

/** Live figures shown in the panel's <output> readouts. Omitted fields keep their last value. */
export interface Readouts {
  /** Arc length of the path, px. */
  pathLength: number;
  /** Number of curve samples drawn. */
  samples: number;
  /** Time of the last interpolation (createSpline + sampleSpline), ms. */
  interpolationMs: number;
  /** Time of the last arc-length parameterisation, ms. */
  parameterisationMs: number;
  /** The sprite's distance along the path, px. */
  distance: number;
  /** The sprite's measured speed, px/s. */
  speed: number;
  /** The sprite's heading, degrees (0 = right), in the document's heading convention (see headingConvention.ts). */
  heading: number;
  /** Whether the sprite is drawn mirrored. */
  mirrored: boolean;
}

export type MessageLevel = 'error' | 'warning' | 'info';

export interface Panel {
  /** The "Lecture mode" toggle (src/ui/lectureMode.ts wires it). */
  readonly lectureButton: HTMLButtonElement;
  /** Updates the readouts; writes to the DOM only what changed. */
  setReadouts(values: Partial<Readouts>): void;
  /** Shows the selected point's overrides after the selection changed (cheap when nothing did). */
  syncSelection(): void;
  /**
   * Enables Undo and Redo as the store allows them now (cheap when nothing changed): a pending undo, redo or
   * load of a large document changes what they would do before the document does.
   */
  syncHistory(): void;
  /**
   * Adds the "Selected point" group after the Path section, made by `create` (src/ui/pointTcbGroup.ts, built
   * after the first frame: it is hidden until a point is selected); once.
   */
  addPointGroup(create: typeof createPointTcbGroup): void;
  /** Shows "Pause" while playing, "Play" while paused. */
  setPlaying(playing: boolean): void;
  /** Whether there is a path to drive on: without one, Play is disabled and a hint says why. */
  setPlayable(playable: boolean): void;
  /** Opens the help sheet (gestures and shortcuts). */
  openHelp(): void;
  /** Shows a message to the user in the panel's role="alert" element; an empty text clears it. */
  showMessage(text: string, level?: MessageLevel, owner?: string): void;
  /** Who showed the message now visible (the `owner` given to showMessage), or '' when none is. */
  readonly messageOwner: string;
  /** Follows the canvas's selection in the "Points" table (cheap when it did not change). */
  showSelection(index: number | null): void;
  /** Removes every listener the panel added and its store subscription. */
  destroy(): void;
}
