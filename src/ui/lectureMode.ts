// Lecture mode: the canvas fills the screen, drawn at twice the size (lines, markers, points, the sprite),
// with the playback buttons, the readouts and the plots in a strip below it in large type, for a projector
// at the back of a room. `F` or the "Lecture mode" button toggles it; Escape leaves it.
import { isTypingTarget } from '../editor/isTypingTarget';

/** How much larger the canvas draws in lecture mode: every stroke, marker and sprite at this scale. */
export const LECTURE_SCALE = 2;
/** How much larger the motion plots draw in lecture mode (their strip is wider than the panel). */
export const LECTURE_PLOT_SCALE = 1.6;

export interface LectureMode {
  /** Whether lecture mode is on. */
  readonly on: boolean;
  /** Turns lecture mode on or off (entering full screen where the browser allows it). */
  set(on: boolean): void;
}

export interface LectureDeps {
  /** The element that gets the `is-lecture` class (the page's root) and goes full screen. */
  readonly root: HTMLElement;
  /** The "Lecture mode" toggle button (aria-pressed shows its state). */
  readonly button: HTMLButtonElement;
  /** Lecture mode changed: the canvas's drawing scale and layout follow. */
  onChange(on: boolean): void;
  readonly signal: AbortSignal;
}

export function setupLectureMode(deps: LectureDeps): LectureMode {
  const { root, button, signal } = deps;
  let on = false;
  button.setAttribute('aria-pressed', 'false');

  const set = (next: boolean): void => {
    if (next === on) return;
    on = next;
    root.classList.toggle('is-lecture', on);
    button.setAttribute('aria-pressed', String(on));
    // Full screen is a nicety: refused (no user gesture, an iframe, a headless browser) the mode still works
    // inside the window.
    if (on && !document.fullscreenElement) {
      // (Some phone browsers have no requestFullscreen at all: the call then throws inside the promise.)
      Promise.resolve()
        .then(() => root.requestFullscreen({ navigationUI: 'hide' }))
        .catch(() => undefined);
    } else if (!on && document.fullscreenElement) {
      document.exitFullscreen().catch(() => undefined);
    }
    deps.onChange(on);
  };

  button.addEventListener(
    'click',
    () => {
      set(!on);
    },
    { signal },
  );
  window.addEventListener(
    'keydown',
    (e) => {
      if (e.ctrlKey || e.metaKey || e.altKey || isTypingTarget(e.target, true)) return;
      // Keys inside an open dialog (Help, Recent) are the dialog's: Escape closes it, not lecture mode.
      if (e.target instanceof Element && e.target.closest('dialog[open]')) return;
      if (e.key === 'f' || e.key === 'F') {
        e.preventDefault();
        set(!on);
      } else if (e.key === 'Escape' && on) {
        set(false);
      }
    },
    { signal },
  );
  // Leaving full screen with the browser's own Escape also leaves lecture mode.
  document.addEventListener(
    'fullscreenchange',
    () => {
      if (!document.fullscreenElement && on) set(false);
    },
    { signal },
  );

  return {
    get on() {
      return on;
    },
    set,
  };
}
