// The control panel: native, labelled controls for every setting, live readouts, one message area.
// Every change goes through the store as a settings commit; the panel re-renders from the store, so undo,
// redo and loading a document update it too.
import './panel.css';
import { clearPoints, LIMITS, setSettings, type Settings, type Store } from '../document';
import type { Profile } from '../motion/types';
import { checkboxControl, el, group, hint, numberControl, selectControl, type NumberControl } from './controls';
import { createFieldErrors } from './fieldErrors';
import { setupHeader } from './header';
import { createHelp } from './help';
import { icon, type IconName } from './icons';
import { createMessage } from './message';
import type { MessageLevel, Panel, PanelActions } from './panelTypes';
import { createParamPairs, readPair } from './profileParams';
import { createReadouts } from './readouts';
import { validateNumber, type NumberSpec } from './validateNumber';

type NumericKey = 'tension' | 'grain' | 'density' | 'speed';

interface NumericField {
  key: NumericKey;
  spec: NumberSpec;
  ctl: NumberControl;
}

const TENSION_HINT = 'τ = 0: straight segments; 0.5: Catmull-Rom; higher swings wider.';
const TENSION_OFF = 'Tension applies to Cardinal curves only.';
const ENDS_HINT = 'How an open curve reaches its first and last points.';
const ENDS_OFF_BEZIER = 'Bézier curves have no end rule.';
const ENDS_OFF_CLOSED = 'A closed curve has no ends.';

function button(name: IconName, label: string, className = ''): HTMLButtonElement {
  const b = el('button', `pl-button ${className}`.trim());
  b.type = 'button';
  b.append(icon(name), el('span', 'pl-button-text', label));
  return b;
}

function setDisabled(control: HTMLInputElement | HTMLSelectElement | HTMLButtonElement, off: boolean): void {
  if (control.disabled !== off) control.disabled = off;
}

function setText(node: HTMLElement, text: string): void {
  if (node.textContent !== text) node.textContent = text;
}

/** Builds the panel inside `root` (the page's `<aside>`), keeping its header's title. */
export function setupPanel(root: HTMLElement, store: Store, actions: PanelActions): Panel {
  root.classList.add('pl-panel');
  const body = el('div', 'pl-body');
  body.id = 'pl-panel-body';
  setupHeader(root, body);

  const message = createMessage();

  // --- actions
  const play = button('play', 'Play', 'is-primary');
  const restart = button('restart', 'Restart');
  const undo = button('undo', 'Undo');
  const redo = button('redo', 'Redo');
  const clear = button('clear', 'Clear');
  const fit = button('fit', 'Fit');
  const actionBar = el('div', 'pl-actions');
  actionBar.setAttribute('role', 'group');
  actionBar.setAttribute('aria-label', 'Actions');
  const playback = el('div', 'pl-actions-play');
  playback.append(play, restart);
  const editing = el('div', 'pl-actions-edit');
  editing.append(undo, redo, clear, fit);
  actionBar.append(playback, editing);

  play.addEventListener('click', () => {
    actions.togglePlay();
  });
  restart.addEventListener('click', () => {
    actions.restart();
  });
  fit.addEventListener('click', () => {
    actions.fit();
  });
  undo.addEventListener('click', () => store.undo());
  redo.addEventListener('click', () => store.redo());
  clear.addEventListener('click', () => {
    const edit = clearPoints(store.doc);
    store.commit(edit.doc, { change: edit.change });
  });

  const errors = createFieldErrors(message);

  // Declared here, assigned below: commits re-render when the store refuses an edit.
  let render: (force: boolean) => void = () => undefined;
  const commitSettings = (patch: Partial<Settings>, merge?: string): void => {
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

  // --- curve
  const curveGroup = group('Path');
  const kind = selectControl('Curve', [
    ['cardinal', 'Cardinal'],
    ['blended-parabola', 'Blended Parabolas'],
    ['b-spline', 'B-spline (uniform cubic)'],
    ['bezier', 'Bézier'],
  ]);
  const tension = numberControl({ label: 'Tension', ...LIMITS.tension, slider: true });
  const tensionHint = hint(tension.input, TENSION_HINT);
  tension.row.append(tensionHint);
  const ends = selectControl('Ends', [
    ['reflect', 'Reflect'],
    ['duplicate', 'Duplicate'],
    ['none', 'None'],
  ]);
  const endsHint = hint(ends.select, ENDS_HINT);
  ends.row.append(endsHint);
  const closed = checkboxControl('Closed');
  curveGroup.append(kind.row, tension.row, ends.row, closed.row);

  // --- drawing
  const drawGroup = group('Drawing');
  const grain = numberControl({ label: 'Grain', ...LIMITS.grain, slider: true });
  grain.row.append(hint(grain.input, 'Curve samples per segment.'));
  const density = numberControl({ label: 'Density', ...LIMITS.density, slider: true });
  density.row.append(hint(density.input, 'Markers per segment.'));
  const showPolygon = checkboxControl('Show control polygon');
  const showMarkers = checkboxControl('Show markers');
  const showCurve = checkboxControl('Show curve');
  const shows = el('div', 'pl-checks');
  shows.append(showPolygon.row, showMarkers.row, showCurve.row);
  drawGroup.append(grain.row, density.row, shows);

  // --- motion
  const motionGroup = group('Movement');
  const arcLength = checkboxControl('Arc-length parameterisation');
  const arcMethod = selectControl('Arc-length method', [
    ['simpson', 'Simpson'],
    ['gauss', 'Gauss–Legendre'],
    ['chords', 'Chords'],
  ]);
  const speed = numberControl({ label: 'Target speed', ...LIMITS.speed, unit: 'px/s', slider: true });
  const motion = selectControl('Motion', [
    ['uniform', 'Uniform'],
    ['accelerate', 'Accelerate'],
    ['decelerate', 'Decelerate'],
    ['ease-in-out', 'Ease in–out'],
    ['sine-pieces', 'Sine pieces'],
    ['parabolic', 'Parabolic'],
  ]);
  const pairs = createParamPairs();
  const loop = selectControl('Loop', [
    ['once', 'Once'],
    ['loop', 'Loop'],
    ['ping-pong', 'Ping-pong'],
  ]);
  const sprite = selectControl('Sprite', [
    ['car', 'Car'],
    ['walker', 'Walker'],
  ]);
  motionGroup.append(arcLength.row, arcMethod.row, speed.row, motion.row, ...pairs.map((p) => p.row));
  motionGroup.append(loop.row, sprite.row);

  const readouts = createReadouts();
  body.append(curveGroup, drawGroup, motionGroup, readouts.element, createHelp());
  root.append(message.element, actionBar, body);

  // --- numeric settings: number input + slider, live, one undo step per drag or typing run
  const numeric: readonly NumericField[] = [
    { key: 'tension', spec: { label: 'Tension', ...LIMITS.tension }, ctl: tension },
    { key: 'grain', spec: { label: 'Grain', ...LIMITS.grain, integer: true }, ctl: grain },
    { key: 'density', spec: { label: 'Density', ...LIMITS.density, integer: true }, ctl: density },
    { key: 'speed', spec: { label: 'Target speed', ...LIMITS.speed, unit: 'px/s' }, ctl: speed },
  ];
  for (const f of numeric) {
    const { input, slider } = f.ctl;
    input.addEventListener('input', () => {
      const r = validateNumber(input.value, f.spec, input.validity.badInput);
      if (!r.ok) {
        errors.set(input, r.message);
        return;
      }
      errors.clear(input);
      if (slider) slider.value = String(r.value);
      commitSettings({ [f.key]: r.value }, `field:${f.key}`);
    });
    input.addEventListener('change', () => {
      store.endMerge();
    });
    if (!slider) continue;
    slider.addEventListener('input', () => {
      input.value = slider.value;
      errors.clear(input);
      commitSettings({ [f.key]: Number(slider.value) }, `slider:${f.key}`);
    });
    slider.addEventListener('change', () => {
      store.endMerge();
    });
  }

  // --- profile parameters: committed only as a valid, ordered pair
  for (const p of pairs) {
    for (const input of [p.low.input, p.high.input]) {
      input.addEventListener('input', () => {
        const profile = readPair(p, input, errors);
        if (profile) commitSettings({ profile }, `field:${p.kind}`);
      });
      input.addEventListener('change', () => {
        store.endMerge();
      });
    }
  }

  // --- selects and checkboxes: one undo step each
  kind.select.addEventListener('change', () => {
    commitSettings({ kind: kind.select.value as Settings['kind'] });
  });
  ends.select.addEventListener('change', () => {
    commitSettings({ ends: ends.select.value as Settings['ends'] });
  });
  arcMethod.select.addEventListener('change', () => {
    commitSettings({ arcMethod: arcMethod.select.value as Settings['arcMethod'] });
  });
  loop.select.addEventListener('change', () => {
    commitSettings({ loop: loop.select.value as Settings['loop'] });
  });
  sprite.select.addEventListener('change', () => {
    commitSettings({ sprite: sprite.select.value as Settings['sprite'] });
  });
  motion.select.addEventListener('change', () => {
    const value = motion.select.value as Profile['kind'];
    const p = pairs.find((q) => q.kind === value);
    const profile: Profile = p
      ? p.profile(...p.memory)
      : { kind: value as 'uniform' | 'accelerate' | 'decelerate' | 'ease-in-out' };
    commitSettings({ profile });
  });
  const checks: readonly [HTMLInputElement, 'closed' | 'showPolygon' | 'showMarkers' | 'showCurve' | 'arcLength'][] = [
    [closed.input, 'closed'],
    [showPolygon.input, 'showPolygon'],
    [showMarkers.input, 'showMarkers'],
    [showCurve.input, 'showCurve'],
    [arcLength.input, 'arcLength'],
  ];
  for (const [input, key] of checks) {
    input.addEventListener('change', () => {
      commitSettings({ [key]: input.checked });
    });
  }

  // --- render from the store, touching the DOM only where a value changed
  const writeNumber = (input: HTMLInputElement, value: number, force: boolean): void => {
    if (errors.has(input)) {
      if (!force) return; // keep what the user is typing
      errors.clear(input);
    }
    if (input.value === '' || Number(input.value) !== value) input.value = String(value);
  };
  const writeSelect = (select: HTMLSelectElement, value: string): void => {
    if (select.value !== value) select.value = value;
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
      for (const [input, key] of checks) if (input.checked !== s[key]) input.checked = s[key];

      const cardinal = s.kind === 'cardinal';
      setDisabled(tension.input, !cardinal);
      if (tension.slider) setDisabled(tension.slider, !cardinal);
      setText(tensionHint, cardinal ? TENSION_HINT : TENSION_OFF);
      const endsOff = s.kind === 'bezier' || s.closed;
      setDisabled(ends.select, endsOff);
      setText(endsHint, s.kind === 'bezier' ? ENDS_OFF_BEZIER : s.closed ? ENDS_OFF_CLOSED : ENDS_HINT);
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
    setDisabled(undo, !store.canUndo);
    setDisabled(redo, !store.canRedo);
  };
  store.subscribe((_doc, change) => {
    render(change.kind === 'all');
  });
  render(true);

  let playing = false;
  const playText = play.querySelector<HTMLElement>('.pl-button-text');
  return {
    setReadouts: (values) => {
      readouts.update(values);
    },
    setPlaying(next) {
      if (next === playing) return;
      playing = next;
      if (playText) playText.textContent = next ? 'Pause' : 'Play';
      play.firstElementChild?.replaceWith(icon(next ? 'pause' : 'play'));
    },
    showMessage(text: string, level: MessageLevel = 'info') {
      message.show(text, level, text ? 'app' : '');
    },
  };
}
