// The control panel: native, labelled controls for every setting, live readouts, one message area.
// Every change goes through the store as a settings commit; the panel re-renders from the store, so undo,
// redo and loading a document update it too.
import './panel.css';
import { clearPoints, setSettings, type PathDocument, type Settings, type Store } from '../document';
import { createAboutCurves } from './aboutCurves';
import { el, hint } from './controls';
import { createFieldErrors } from './fieldErrors';
import { setupHeader } from './header';
import { icon, type IconName } from './icons';
import { createMessage } from './message';
import { wireNumericFields } from './numericFields';
import type { MessageLevel, Panel, PanelActions } from './panelTypes';
import { createPhoneViews } from './phoneViews';
import type { createPointTcbGroup, PointTcbGroup } from './pointTcbGroup';
import { createPointsTable } from './pointsSection';
import { isPairKind } from './profileParams';
import { createReadouts } from './readouts';
import {
  createSettingsControls,
  ENDS_HINT,
  ENDS_OFF_BEZIER,
  ENDS_OFF_CLOSED,
  ENDS_OFF_NATURAL,
  TENSION_HINT,
  TENSION_OFF,
} from './settingsControls';

/** A button with an icon, its name, and a title saying what it does and its shortcut. */
function button(name: IconName, label: string, title: string, className = ''): HTMLButtonElement {
  const b = el('button', `pl-button ${className}`.trim());
  b.type = 'button';
  b.title = title;
  b.append(icon(name), el('span', 'pl-button-text', label));
  return b;
}

const PLAY_TITLE = 'Play (Space, with the canvas focused)';
const PAUSE_TITLE = 'Pause (Space, with the canvas focused)';
export const PLAY_HINT = 'Add two points on the canvas, or pick an example, to play.';

function setDisabled(control: HTMLInputElement | HTMLSelectElement | HTMLButtonElement, off: boolean): void {
  if (control.disabled !== off) control.disabled = off;
}

function setText(node: HTMLElement, text: string): void {
  if (node.textContent !== text) node.textContent = text;
}

/** Builds the panel inside `root` (the page's `<aside>`), keeping its header's title. */
export function setupPanel(root: HTMLElement, store: Store, actions: PanelActions): Panel {
  // One signal removes every listener the panel adds.
  const listening = new AbortController();
  const signal = listening.signal;
  root.classList.add('pl-panel');
  const body = el('div', 'pl-body');
  body.id = 'pl-panel-body';
  const message = createMessage(signal);
  const sayError = (text: string): void => {
    message.show(text, 'error', 'app');
  };
  const header = setupHeader(root, body, sayError);

  // --- actions
  const play = button('play', 'Play', PLAY_TITLE, 'is-primary');
  const restart = button('restart', 'Restart', 'Back to the start of the path');
  const undo = button('undo', 'Undo', 'Undo (Ctrl+Z, ⌘Z)');
  const redo = button('redo', 'Redo', 'Redo (Ctrl+Shift+Z or Ctrl+Y, ⇧⌘Z)');
  const clear = button('clear', 'Clear', 'Remove every point (Undo brings them back)');
  const fit = button('fit', 'Fit', 'Frame the whole path in the canvas');
  const lecture = button(
    'lecture',
    'Lecture mode',
    'Lecture mode (F): full screen, large type; Escape leaves',
    'is-lecture-toggle',
  );
  const actionBar = el('div', 'pl-actions');
  actionBar.setAttribute('role', 'group');
  actionBar.setAttribute('aria-label', 'Actions');
  const playback = el('div', 'pl-actions-play');
  playback.append(play, restart);
  const editing = el('div', 'pl-actions-edit');
  editing.append(undo, redo, clear, fit, lecture);
  const playHint = hint(play, PLAY_HINT);
  playHint.classList.add('pl-play-hint');
  actionBar.append(playback, playHint, editing);

  const onClick = (target: HTMLElement, run: () => void): void => {
    target.addEventListener('click', run, { signal });
  };
  onClick(play, () => {
    actions.togglePlay();
  });
  onClick(restart, () => {
    actions.restart();
  });
  onClick(fit, () => {
    actions.fit();
  });
  onClick(undo, () => store.undo());
  onClick(redo, () => store.redo());
  onClick(clear, () => {
    const edit = clearPoints(store.doc);
    store.commit(edit.doc, { change: edit.change });
  });

  const errors = createFieldErrors(message);

  // Declared here, assigned below: commits re-render when the store refuses an edit.
  let render: (force: boolean) => void = () => undefined;
  /**
   * Each setting's latest choice, by number: a choice that waited commits only if none came after it, and
   * if no undo or redo came meanwhile (which the panel shows, the choice still waiting, as stepping back or
   * forward over it). A load that lands meanwhile (an example chosen before it) does not drop it.
   */
  const choices = new Map<string, number>();
  /** The documents the panel has shown: one shown again is an undo's or a redo's. */
  const shownDocs = new WeakSet<PathDocument>([store.doc]);
  let choiceCount = 0;
  const commitSettings = (patch: Partial<Settings>, merge?: string): void => {
    const choice = ++choiceCount;
    const keys = Object.keys(patch);
    for (const key of keys) choices.set(key, choice);
    const wait = actions.settingsReady?.(patch) ?? null;
    if (wait) {
      void wait.then((loaded) => {
        if (!keys.every((key) => choices.get(key) === choice)) return;
        if (loaded) commitNow(patch, merge);
        else render(true);
      });
      return;
    }
    commitNow(patch, merge);
  };
  const commitNow = (patch: Partial<Settings>, merge?: string): void => {
    let edit;
    try {
      edit = setSettings(store.doc, patch);
    } catch (error) {
      message.show(error instanceof Error ? error.message : String(error), 'error', 'app');
      render(true);
      return;
    }
    if (edit.doc === store.doc) return;
    store.commit(edit.doc, { change: edit.change, merge });
    // A guarded store may refuse the edit (and say why); then the controls go back to the document.
    if (store.doc !== edit.doc) render(true);
  };

  const c = createSettingsControls();
  const {
    kind,
    tension,
    tensionHint,
    ends,
    endsHint,
    arcMethod,
    motion,
    loop,
    sprite,
    spriteAnchor,
    pairs,
    numeric,
    checks,
  } = c;
  const readouts = createReadouts();
  const points = createPointsTable({
    store,
    message,
    selected: () => actions.selectedPoint(),
    select: (index) => {
      actions.selectPoint(index);
    },
    signal,
  });
  /** The "Selected point" group, after the Path section once added (addPointGroup). */
  let pointGroup: PointTcbGroup | null = null;
  const [pathGroup, ...otherGroups] = c.groups;
  body.append(pathGroup!, points.element, ...otherGroups, readouts.element, createAboutCurves(sayError, signal));
  root.append(message.element, actionBar, createPhoneViews(root, signal), body);

  // --- numeric settings and profile parameters: typed values on Enter or blur, sliders live
  const fields = wireNumericFields(numeric, pairs, {
    errors,
    commit: commitSettings,
    endMerge: () => {
      store.endMerge();
    },
    settings: () => store.doc.settings,
    signal,
  });

  // --- selects and checkboxes: one undo step each
  const onChange = (target: HTMLElement, run: () => void): void => {
    target.addEventListener('change', run, { signal });
  };
  onChange(kind.select, () => {
    commitSettings({ kind: kind.value() });
  });
  onChange(ends.select, () => {
    commitSettings({ ends: ends.value() });
  });
  onChange(arcMethod.select, () => {
    commitSettings({ arcMethod: arcMethod.value() });
  });
  onChange(loop.select, () => {
    commitSettings({ loop: loop.value() });
  });
  onChange(sprite.select, () => {
    commitSettings({ sprite: sprite.value() });
  });
  onChange(spriteAnchor.select, () => {
    commitSettings({ spriteAnchor: spriteAnchor.value() });
  });
  onChange(motion.select, () => {
    const value = motion.value();
    if (!isPairKind(value)) {
      commitSettings({ profile: { kind: value } });
      return;
    }
    // A pair profile comes back with the parameters last used for it.
    const p = pairs.find((q) => q.kind === value);
    if (p) commitSettings({ profile: p.profile(...p.memory) });
  });
  for (const [input, key] of checks) {
    onChange(input, () => {
      commitSettings({ [key]: input.checked });
    });
  }

  // --- render from the store, touching the DOM only where a value changed
  const writeNumber = (input: HTMLInputElement, value: number, force: boolean): void => {
    if (errors.has(input) || fields.typing.has(input)) {
      if (!force) return; // keep what the user is typing
      errors.clear(input);
      fields.typing.delete(input);
    }
    if (input.value === '' || Number(input.value) !== value) input.value = String(value);
  };
  const writeSelect = (select: HTMLSelectElement, value: string): void => {
    if (select.value !== value) select.value = value;
  };
  const syncHistory = (): void => {
    setDisabled(undo, !store.canUndo);
    setDisabled(redo, !store.canRedo);
  };
  let shown: Settings | undefined;
  render = (force: boolean): void => {
    const s = store.doc.settings;
    if (s !== shown || force) {
      shown = s;
      for (const f of numeric) {
        writeNumber(f.ctl.input, s[f.key], force);
        const slider = f.ctl.slider;
        if (slider && Number(slider.value) !== s[f.key]) slider.value = String(s[f.key]);
      }
      writeSelect(kind.select, s.kind);
      writeSelect(ends.select, s.ends);
      writeSelect(arcMethod.select, s.arcMethod);
      writeSelect(motion.select, s.profile.kind);
      writeSelect(loop.select, s.loop);
      writeSelect(sprite.select, s.sprite);
      writeSelect(spriteAnchor.select, s.spriteAnchor);
      for (const [input, key] of checks) if (input.checked !== s[key]) input.checked = s[key];

      const cardinal = s.kind === 'cardinal';
      setDisabled(tension.input, !cardinal);
      if (tension.slider) setDisabled(tension.slider, !cardinal);
      setText(tensionHint, cardinal ? TENSION_HINT : TENSION_OFF);
      const endsOff = s.kind === 'bezier' || s.kind === 'natural' || s.closed;
      setDisabled(ends.select, endsOff);
      setText(
        endsHint,
        s.kind === 'bezier'
          ? ENDS_OFF_BEZIER
          : s.kind === 'natural'
            ? ENDS_OFF_NATURAL
            : s.closed
              ? ENDS_OFF_CLOSED
              : ENDS_HINT,
      );
      c.curveFields.showFor(s.kind);
      setDisabled(arcMethod.select, !s.arcLength);

      const prof = s.profile;
      for (const p of pairs) {
        const active = prof.kind === p.kind;
        if (p.row.hidden === active) p.row.hidden = !active;
        if (!active) {
          // A hidden field cannot be fixed, so it must not hold an error.
          errors.clear(p.low.input);
          errors.clear(p.high.input);
          continue;
        }
        const vals = p.values(prof) ?? p.memory;
        p.memory = vals;
        writeNumber(p.low.input, vals[0], force);
        writeNumber(p.high.input, vals[1], force);
      }
    }
    syncHistory();
    pointGroup?.sync(force);
  };
  const unsubscribe = store.subscribe((doc, change) => {
    // An edit went through: a refused value's message is old news.
    errors.resolved();
    if (change.kind === 'all' && shownDocs.has(doc)) choices.clear();
    shownDocs.add(doc);
    render(change.kind === 'all');
  });
  render(true);

  let playing = false;
  const playText = play.querySelector<HTMLElement>('.pl-button-text');
  return {
    lectureButton: lecture,
    setReadouts: (values) => {
      readouts.update(values);
    },
    syncSelection() {
      pointGroup?.sync();
    },
    syncHistory,
    addPointGroup(create: typeof createPointTcbGroup) {
      if (pointGroup) return;
      pointGroup = create(store, () => actions.selectedPoint(), errors, signal);
      pathGroup!.after(pointGroup.element);
      pointGroup.sync(true);
    },
    setPlaying(next) {
      if (next === playing) return;
      playing = next;
      if (playText) playText.textContent = next ? 'Pause' : 'Play';
      play.title = next ? PAUSE_TITLE : PLAY_TITLE;
      play.firstElementChild?.replaceWith(icon(next ? 'pause' : 'play'));
      header.setDriving(next);
    },
    setPlayable(playable) {
      setDisabled(play, !playable);
      if (playHint.hidden === playable) return;
      playHint.hidden = playable;
    },
    openHelp: () => {
      header.openHelp();
    },
    showSelection: (index) => {
      points.showSelection(index);
    },
    showMessage(text: string, level: MessageLevel = 'info', owner = 'app') {
      message.show(text, level, text ? owner : '');
    },
    get messageOwner() {
      return message.owner;
    },
    destroy() {
      listening.abort();
      header.destroy();
      unsubscribe();
    },
  };
}
