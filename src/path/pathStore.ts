import type { Change, CommitOptions, PathDocument, Store } from '../document';
import type { PathModel } from './pathModel';

/** Longest stretch of a stepped recompute run in one task, ms: well under the 200 ms a task may take. */
const SLICE_MS = 30;
/**
 * A frame's time, ms (at 60 Hz, rounded down). A slice that overran its SLICE_MS by more (one step longer than the rest, as a large
 * document's first) has the next wait that long, which leaves the page room to draw a frame between the two
 * rather than both falling in one gap between frames.
 */
export const FRAME_MS = 16;
const pauseAfter = (end: number): number => (performance.now() - end > FRAME_MS ? FRAME_MS : 0);

/** What the path store tells the app besides errors. */
export interface PathStoreEvents {
  /** A large document started (`doc`) or stopped (null) waiting for its geometry. */
  readonly onPending?: (doc: PathDocument | null) => void;
  /**
   * Every marker is current again: a run of merged edits ended (a drag, a slider released), or the markers a
   * lone move of a long path deferred (PathModel.update) were completed in slices after it.
   */
  readonly onMarkersCurrent?: () => void;
}

/**
 * The document store the app edits through, and the one place the derived path is recomputed. A commit
 * first brings `model` up to date with the new document; when the math refuses it (a RangeError, say),
 * `onError` gets the error and the document stays as it was — no commit, no undo step. A large document
 * (see PathModel.updateSteps) is recomputed in slices of SLICE_MS across tasks, so that the page keeps
 * drawing and answering meanwhile; the document becomes current only when its geometry is complete
 * (`pending` holds it until then, and `events.onPending` hears when it starts and stops waiting). The last choice
 * wins: any commit, undo or redo meanwhile abandons the pending one. Undo and redo restore documents that
 * were committed before: one of a large path is recomputed in steps as a commit is, and the history moves only
 * when its geometry is complete. An undo or redo meanwhile counts from where the pending one would land: two
 * undos go back two steps, and an undo while a large document loads cancels the load (a load that is the next
 * value of a merged run, whose undo step it would join, is undone with that step). An endMerge while a merged
 * commit is pending ends the run once that commit has landed, so that it still joins the run's undo step.
 * Otherwise the model follows the base store as it notifies (this store subscribes first, so every other
 * listener sees the model already current).
 * Everything else forwards to `store`.
 */
export function createPathStore(
  store: Store,
  model: PathModel,
  onError: (error: unknown) => void,
  events: PathStoreEvents = {},
): Store {
  const { onPending, onMarkersCurrent } = events;
  store.subscribe((doc, change) => {
    if (model.doc === doc) return;
    try {
      model.update(doc, change);
    } catch (error) {
      onError(error);
    }
  });
  /**
   * The pending recompute: of `doc`, which `finish` then makes current (a commit, or a move `shift` steps back
   * through the history; 0 for a commit). `merge`: a commit's merge key. `mergeEnded`: endMerge came while this
   * merged commit was pending; the run it belongs to ends once it has landed (it still joins that run's undo
   * step), or when it is abandoned. `undoable`: a commit's own option (true for a move through the history).
   */
  let job: {
    doc: PathDocument;
    shift: number;
    merge: string | undefined;
    undoable: boolean;
    mergeEnded: boolean;
    steps: Generator<void, void, void>;
    finish: () => void;
  } | null = null;
  /**
   * The markers a drag or a lone move deferred, completed in slices after it. An edit meanwhile that moves
   * the model to another document ends it without effect (the model then completes or defers them itself).
   */
  let markerJob: { steps: Generator<void, boolean, void> } | null = null;
  const runMarkers = (current: NonNullable<typeof markerJob>): void => {
    if (markerJob !== current) return;
    const end = performance.now() + SLICE_MS;
    let r: IteratorResult<void, boolean>;
    try {
      while (!(r = current.steps.next()).done) {
        if (performance.now() >= end) {
          setTimeout(runMarkers, pauseAfter(end), current);
          return;
        }
      }
    } catch (error) {
      markerJob = null;
      onError(error);
      return;
    }
    markerJob = null;
    if (r.value) onMarkersCurrent?.();
  };
  /** Brings the deferred markers up to date, in slices when that is heavy, then tells the app. */
  const completeMarkers = (): void => {
    const steps = model.completeMarkersSteps();
    if (steps !== null) {
      markerJob = { steps };
      setTimeout(runMarkers, 0, markerJob);
      return;
    }
    model.completeMarkers();
    onMarkersCurrent?.();
  };
  /** After a change that is not part of a merged run: the markers a lone move of a long path deferred. */
  const afterLoneChange = (): void => {
    if (model.markerRuns !== null) completeMarkers();
  };

  /** Whether a commit with merge key `merge` would join the base store's current undo step (see createStore). */
  const joinsStep = (merge: string | undefined): boolean =>
    merge !== undefined && merge === store.mergeKey && store.peek(1) !== null;

  const abandon = (): void => {
    if (job === null) return;
    const ended = job.mergeEnded;
    job = null;
    if (ended) store.endMerge();
    onPending?.(null);
  };
  const run = (current: NonNullable<typeof job>): void => {
    if (job !== current) return;
    const end = performance.now() + SLICE_MS;
    try {
      while (!current.steps.next().done) {
        if (performance.now() >= end) {
          setTimeout(run, pauseAfter(end), current);
          return;
        }
      }
    } catch (error) {
      abandon();
      onError(error);
      return;
    }
    job = null;
    onPending?.(null);
    current.finish();
  };

  /**
   * Moves `by` steps through the history (1: undo, −1: redo), counted from where a pending undo or redo would
   * land. False, with nothing changed, when the history does not reach that far.
   */
  const travel = (by: number): boolean => {
    if (by === 0 || !Number.isInteger(by)) return false;
    if (job !== null && job.shift === 0) {
      // A pending commit would land one step past the store's document, with nothing ahead of it: an undo
      // cancels it (a longer one goes on back from the store's document), and there is nothing to redo. One
      // that would join the store's step (the next value of a merged run) would be undone with that step:
      // the undo then goes back from the store's document, to before the run.
      if (by < 0) return false;
      const joins = job.undoable && joinsStep(job.merge);
      abandon();
      return joins ? travel(by) : by === 1 || travel(by - 1);
    }
    const shift = (job?.shift ?? 0) + by;
    const target = shift === 0 ? null : store.peek(shift);
    if (shift !== 0 && target === null) return false;
    abandon();
    if (target === null) return true;
    // Undoing a drag or a nudge moves one point back: the model then recomputes the segments it shapes, as for
    // the move itself, rather than the whole path.
    const index = onlyMovedPoint(store.doc, target);
    const change: Change = index >= 0 ? { kind: 'point', index } : { kind: 'all' };
    let steps: Generator<void, void, void> | null;
    try {
      steps = model.updateSteps(target, change);
      if (steps === null && change.kind === 'point' && model.doc === store.doc) model.update(target, change);
    } catch (error) {
      onError(error);
      return false;
    }
    if (steps === null) {
      const moved = store.travel(shift);
      afterLoneChange();
      return moved;
    }
    const current = {
      doc: target,
      shift,
      merge: undefined,
      undoable: true,
      mergeEnded: false,
      steps,
      finish: () => {
        store.travel(shift);
      },
    };
    job = current;
    onPending?.(target);
    setTimeout(run, 0, current);
    return true;
  };

  return {
    get doc() {
      return store.doc;
    },
    get pending() {
      return job?.doc ?? null;
    },
    // Counted from where a pending commit, undo or redo would land, as `travel` counts.
    get canUndo() {
      if (job !== null && job.shift === 0) return true;
      return store.peek((job?.shift ?? 0) + 1) !== null;
    },
    get canRedo() {
      if (job !== null && job.shift === 0) return false;
      const shift = (job?.shift ?? 0) - 1;
      return shift === 0 || store.peek(shift) !== null;
    },
    get merging() {
      return store.merging && job?.mergeEnded !== true;
    },
    get mergeKey() {
      return job?.mergeEnded === true ? undefined : store.mergeKey;
    },
    commit(next: PathDocument, options: CommitOptions = {}) {
      // The document being loaded again changes nothing; the one a pending undo would land on is committed anew.
      if (job?.doc === next && job.shift === 0) return;
      abandon();
      if (next === store.doc) return;
      const change = options.change ?? { kind: 'all' };
      let steps: Generator<void, void, void> | null;
      try {
        steps = model.updateSteps(next, change);
        // A merged run of point moves (a drag) may defer the markers off screen until it ends.
        if (steps === null) model.update(next, change, options.merge !== undefined);
      } catch (error) {
        onError(error);
        return;
      }
      if (steps === null) {
        store.commit(next, options);
        if (options.merge === undefined) afterLoneChange();
        return;
      }
      const current = {
        doc: next,
        shift: 0,
        merge: options.merge,
        undoable: options.undoable ?? true,
        mergeEnded: false,
        steps,
        finish: () => {
          store.commit(next, options);
          if (current.mergeEnded) store.endMerge();
        },
      };
      job = current;
      onPending?.(next);
      setTimeout(run, 0, current);
    },
    endMerge: () => {
      // A merged commit still pending belongs to the run being ended: the run ends once it has landed.
      if (job !== null && job.merge !== undefined) job.mergeEnded = true;
      else store.endMerge();
      completeMarkers();
    },
    undo: () => travel(1),
    redo: () => travel(-1),
    peek: (steps) => store.peek(steps),
    travel,
    subscribe: (listener) => store.subscribe(listener),
  };
}

/**
 * The index of the one point that differs between `a` and `b`, two documents of the same history, or −1 when
 * none or several do or the lists differ in length. Edits copy the point list and replace what they change, so
 * an unchanged point is the same object in both.
 */
function onlyMovedPoint(a: PathDocument, b: PathDocument): number {
  const p = a.points;
  const q = b.points;
  if (p === q || p.length !== q.length) return -1;
  let moved = -1;
  for (let i = 0; i < p.length; i++) {
    if (p[i] === q[i]) continue;
    if (moved >= 0) return -1;
    moved = i;
  }
  return moved;
}
