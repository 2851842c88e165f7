// The sprite's playback, wired to the app: the playback clock advanced by the one animation loop's time,
// the sprite drawn where the clock puts it, telemetry and plots fed each frame. main.ts builds it, hands
// its draw function to the loop and its actions to the panel.
import type { PathDocument, Settings } from '../document/types';
import {
  createPathPosition,
  createPlayback,
  createTelemetry,
  distanceFraction,
  durationFor,
  inverseDistanceFraction,
  motionSeries,
  pathPosition,
  updateHeading,
  type ArcLookup,
  type HeadingState,
  type Profile,
} from '../motion';
import type { Spline } from '../spline/types';
import type { Panel, Readouts } from './panelTypes';
import type { Plots } from './plots';

/** Car length and walker height, CSS px: the sprite keeps its size on screen whatever the zoom. */
export const CAR_SIZE = 56;
export const WALKER_SIZE = 46;

/**
 * Where and how a sprite is drawn this frame (the shape of render's SpritePose): centre x, y in world px,
 * rotation `angle` in radians (clockwise on screen), `mirrored` (flipped left-to-right after the rotation),
 * and `odometer`, the total distance travelled in px (never decreasing).
 */
export interface SpriteFrame {
  x: number;
  y: number;
  angle: number;
  mirrored: boolean;
  odometer: number;
}

/** Draws one sprite at `pose` on a context carrying the world transform; `size` in the same px as the pose. */
export type DrawSprite = (ctx: CanvasRenderingContext2D, pose: Readonly<SpriteFrame>, style: { size: number }) => void;

/** The sprite drawings playback uses (src/render's drawCar and drawWalker, passed in by main.ts). */
export interface SpriteDrawings {
  /** The car; `size` is its length, nose to tail. */
  readonly drawCar: DrawSprite;
  /** The walker; `size` is its height, head to sole. */
  readonly drawWalker: DrawSprite;
}

export interface PlaybackDeps {
  /** How the sprites are drawn. */
  readonly sprites: SpriteDrawings;
  /** The current document. */
  readonly store: { readonly doc: PathDocument };
  /** The derived geometry; `version` grows whenever the spline or its table changes. */
  readonly model: { readonly spline: Spline; readonly arc: ArcLookup; readonly version: number };
  /** The panel, once it exists (it is built after the playback, which its buttons call). */
  panel(): Panel | undefined;
  /** The motion plots, when shown. */
  readonly plots?: Plots;
  /** Asks the loop for a frame. */
  requestRender(): void;
  /** The page: tab visibility and the reduced-motion preference. */
  readonly win: Window;
}

/** A snapshot of what the sprite shows, for tests and the benchmark. */
export interface SpriteState extends SpriteFrame {
  /** Arc distance from the start of the path, px. */
  distance: number;
  /** Measured speed, px/s (0 while paused). */
  speed: number;
  /** Heading (direction of travel as drawn), degrees, as the readout shows it. */
  headingDeg: number;
}

export interface PlaybackController {
  /** Whether the sprite plays (the Play button shows "Pause"). */
  readonly playing: boolean;
  /** Whether the loop must keep running: playing, the tab visible and a path to drive on. */
  readonly animating: boolean;
  /** Play when paused, pause when playing. */
  togglePlay(): void;
  /** Back to the start of the path, keeping play or pause. */
  restart(): void;
  /** Advances the clock to `now` (rAF time, ms) and draws the sprite; `ctx` carries the world transform. */
  draw(ctx: CanvasRenderingContext2D, view: { readonly scale: number }, now: number): void;
  /** The sprite as last drawn. */
  readonly sprite: Readonly<SpriteState>;
}

/** Whether two profiles are the same curve (kind and parameters), without allocating. */
function sameProfile(a: Profile, b: Profile): boolean {
  if (a === b) return true;
  if (a.kind !== b.kind) return false;
  if (a.kind === 'sine-pieces' && b.kind === 'sine-pieces') return a.k1 === b.k1 && a.k2 === b.k2;
  if (a.kind === 'parabolic' && b.kind === 'parabolic') return a.t1 === b.t1 && a.t2 === b.t2;
  return true;
}

/** The heading's options, shared by every frame (the defaults). */
const HEADING_OPTIONS = {};
/** The readouts while no sprite shows. */
const IDLE_READOUTS: Partial<Readouts> = { distance: 0, speed: 0 };

/**
 * Where the plots' marker goes, as a time fraction ∈ [0, 1] of one forward traversal: the forward time at
 * which the car is where it is now. Going forward that is the clock's own time fraction; on ping-pong's way
 * back the car is at motion fraction 1 − d(t), so the marker is mirrored to the forward time that reaches
 * it (for a symmetric profile simply 1 − t), and the s(t) marker shows the car's real distance.
 */
export function plotTimeFraction(profile: Profile, timeFraction: number, direction: 1 | -1): number {
  if (direction > 0) return timeFraction;
  return inverseDistanceFraction(profile, 1 - distanceFraction(profile, timeFraction));
}

/**
 * The motion fraction (from the start of the path, as the clock's seek() takes it) that puts the sprite at
 * arc distance `distance` px under the given parameterisation.
 */
function fractionAtDistance(arc: ArcLookup, segments: number, arcLength: boolean, distance: number): number {
  if (arcLength) return distance / arc.length;
  const p = arc.at(distance);
  return (p.segment + p.u) / segments;
}

/**
 * Builds the playback. A path already there on the first frame (restored from the autosave) starts
 * playing unless the user prefers reduced motion; a new path waits for Play. The sprite shows from the
 * first Play or Restart until the path is cleared, so it does not sit on the first point while the user
 * draws.
 */
export function setupPlayback(deps: PlaybackDeps): PlaybackController {
  const { store, model, plots, win, sprites } = deps;
  const reduced = win.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false;
  const clock = createPlayback();
  const telemetry = createTelemetry({ windowMs: 250 });
  const pos = createPathPosition();
  const heading: HeadingState = { heading: 0, angle: 0, mirrored: false, target: 0 };
  /** False until the first drawn frame after a restart: the heading then starts at the tangent. */
  let headingValid = false;
  let playing = false;
  /** Whether the first frame has decided on autoplay. */
  let started = false;
  /** Whether the sprite is drawn (see above). */
  let shown = false;
  let hidden = win.document.hidden;
  let lastNow: number | null = null;
  /** Whether the last frame had a path to drive on. */
  let wasDrivable = false;
  let lastDistance = 0;
  let lastFraction = 0;
  let lastDirection = 1;
  let shownSpeed = 0;
  const sprite: SpriteState = {
    x: 0,
    y: 0,
    angle: 0,
    mirrored: false,
    odometer: 0,
    distance: 0,
    speed: 0,
    headingDeg: 0,
  };

  win.document.addEventListener('visibilitychange', () => {
    hidden = win.document.hidden;
    // Coming back: measure the next frame from now, not from when the tab was hidden.
    lastNow = null;
    telemetry.reset();
    if (!hidden) deps.requestRender();
  });

  const setPlaying = (next: boolean): void => {
    if (next === playing) return;
    playing = next;
    if (next) shown = true;
    if (next) clock.play();
    else clock.pause();
    lastNow = null;
    telemetry.reset();
    if (!next) {
      shownSpeed = 0;
      deps.panel()?.setReadouts({ speed: 0 });
    }
    deps.panel()?.setPlaying(next);
    deps.requestRender();
  };

  // What the motion depends on, as last synced; a change of any of these rebuilds the plots.
  let lastVersion = -1;
  let lastSpeed = Number.NaN;
  let lastProfile: Profile | null = null;
  let lastLoop: Settings['loop'] | null = null;
  let lastArcLength: boolean | null = null;
  /** The readouts written each frame: one record, reused. */
  const readouts: Partial<Readouts> = { distance: 0, speed: 0, heading: 0, mirrored: false };

  /** Brings the clock and the plots up to date with the document; returns whether anything changed. */
  const sync = (): boolean => {
    const s = store.doc.settings;
    const profileChanged = lastProfile === null || !sameProfile(s.profile, lastProfile);
    if (
      model.version === lastVersion &&
      s.speed === lastSpeed &&
      !profileChanged &&
      s.loop === lastLoop &&
      s.arcLength === lastArcLength
    ) {
      return false;
    }
    lastVersion = model.version;
    lastSpeed = s.speed;
    // Duration = length / speed: the target speed is the average over one traversal. The clock keeps
    // the fraction travelled when the duration, the profile or the loop mode changes: no jump.
    clock.setDuration(durationFor(model.arc.length, s.speed));
    if (profileChanged) clock.setProfile(s.profile);
    lastProfile = s.profile;
    if (s.loop !== lastLoop) clock.setLoop(s.loop);
    lastLoop = s.loop;
    // Switching the parameterisation keeps the sprite at the same distance along the path.
    if (
      lastArcLength !== null &&
      s.arcLength !== lastArcLength &&
      model.spline.segmentCount > 0 &&
      model.arc.length > 0
    ) {
      clock.seek(fractionAtDistance(model.arc, model.spline.segmentCount, s.arcLength, lastDistance));
    }
    lastArcLength = s.arcLength;
    plots?.setSeries(
      motionSeries({
        arc: model.arc,
        spline: model.spline,
        arcLength: s.arcLength,
        speed: s.speed,
        fraction: (u) => distanceFraction(s.profile, u),
      }),
    );
    return true;
  };

  const draw = (ctx: CanvasRenderingContext2D, view: { readonly scale: number }, now: number): void => {
    const doc = store.doc;
    const s = doc.settings;
    const changed = sync();
    const dt = lastNow === null ? 0 : now - lastNow;
    lastNow = now;
    if (playing && !hidden) clock.advance(dt);
    if (playing && clock.finished) setPlaying(false); // 'once' reached the end

    const spline = model.spline;
    const drivable = spline.segmentCount > 0 && model.arc.length > 0;
    if (!started) {
      started = true;
      if (drivable && !reduced) setPlaying(true);
    }
    if (!drivable && wasDrivable) {
      // The path is gone (Clear, or edited down to nothing): stop and rewind, so the next Play starts the
      // car from the start of the new path and the button says Play meanwhile. (Play pressed on an empty
      // path stays armed: the car starts when the path is drawn.)
      setPlaying(false);
      clock.restart();
      clock.pause();
      shown = false;
      headingValid = false;
    }
    wasDrivable = drivable;
    if (!drivable || !shown) {
      deps.panel()?.setReadouts(IDLE_READOUTS);
      return;
    }
    const fraction = clock.distanceFraction;
    const dir = clock.direction;
    pathPosition(model.arc, spline, s.arcLength, fraction, pos);
    // A wrap to the start (loop mode), a restart or an edit moves the sprite without driving it there:
    // the fraction steps against the direction of travel.
    const wrapped = dir === lastDirection && (dir > 0 ? fraction < lastFraction : fraction > lastFraction);
    const jumped = changed || wrapped;
    lastFraction = fraction;
    lastDirection = dir;
    if (!jumped) sprite.odometer += Math.abs(pos.distance - lastDistance);
    lastDistance = pos.distance;

    // Heading along the direction of travel: reversed on ping-pong's way back.
    updateHeading(headingValid ? heading : null, dir * pos.tx, dir * pos.ty, dt, HEADING_OPTIONS, heading);
    headingValid = true;
    sprite.x = pos.x;
    sprite.y = pos.y;
    sprite.angle = heading.angle;
    sprite.mirrored = heading.mirrored;
    sprite.distance = pos.distance;
    sprite.headingDeg = (heading.heading * 180) / Math.PI;

    ctx.save();
    // The sprite keeps its size on screen: its px are CSS px, so divide by the zoom.
    if (s.sprite === 'walker') sprites.drawWalker(ctx, sprite, { size: WALKER_SIZE / view.scale });
    else sprites.drawCar(ctx, sprite, { size: CAR_SIZE / view.scale });
    ctx.restore();

    if (jumped) telemetry.reset();
    if (playing && !hidden) {
      telemetry.record(now, pos.x, pos.y);
      if (telemetry.ready) shownSpeed = telemetry.speed();
    }
    sprite.speed = shownSpeed;
    readouts.distance = pos.distance;
    readouts.speed = shownSpeed;
    readouts.heading = sprite.headingDeg;
    readouts.mirrored = sprite.mirrored;
    deps.panel()?.setReadouts(readouts);
    plots?.setTime((plotTimeFraction(s.profile, clock.timeFraction, clock.direction) * clock.duration) / 1000);
  };

  return {
    get playing() {
      return playing;
    },
    get animating() {
      return playing && !hidden && model.spline.segmentCount > 0 && model.arc.length > 0;
    },
    togglePlay() {
      setPlaying(!playing);
    },
    restart() {
      clock.restart(); // rewinds and plays
      if (!playing) clock.pause();
      shown = true;
      headingValid = false;
      telemetry.reset();
      lastNow = null;
      deps.requestRender();
    },
    draw,
    sprite,
  };
}

declare module '../editor/testHook' {
  interface PathlabHook {
    /** The sprite's playback (issue 5): its state as last drawn, play/pause/restart. */
    readonly playback?: PlaybackController;
  }
}
