// The fields of the newer curve kinds: "Alpha" for Catmull-Rom (α), "TCB tension", "Continuity" and "Bias"
// for Kochanek–Bartels (settings, committed by the panel's numeric fields like every other setting), and the
// "Selected point" group with the selected point's own overrides, each clearable, each change one undo step.
import './curveFields.css';
import { LIMITS, setPointTcb, type PointTcb, type PointTcbPatch, type Store } from '../document';
import type { SplineKind } from '../spline/types';
import { el, group, hint, numberControl, type NumberControl } from './controls';
import type { FieldErrors } from './fieldErrors';
import type { NumericField } from './settingsControls';
import { validateNumber } from './validateNumber';

export const ALPHA_HINT = 'Presets: 0 uniform, 0.5 centripetal (no cusps or loops), 1 chordal.';
export const KB_HINT = 'Each in [−1, 1]; all 0 is Catmull-Rom. Tension tightens, continuity −1 makes corners.';
export const POINT_HINT = 'Overrides the curve’s values at this point; empty uses them.';

/** The curve-wide fields, to append to the Path group and to the panel's numeric fields. */
export interface CurveSettingFields {
  readonly rows: readonly HTMLElement[];
  readonly numeric: readonly NumericField[];
  /** Shows the fields of `kind` only. */
  showFor(kind: SplineKind): void;
}

export function createCurveSettingFields(): CurveSettingFields {
  const alpha = numberControl({ label: 'Alpha', ...LIMITS.alpha, slider: true });
  alpha.row.append(hint(alpha.input, ALPHA_HINT));
  const kbTension = numberControl({ label: 'TCB tension', ...LIMITS.kbTension, slider: true });
  const continuity = numberControl({ label: 'Continuity', ...LIMITS.kbContinuity, slider: true });
  const bias = numberControl({ label: 'Bias', ...LIMITS.kbBias, slider: true });
  bias.row.append(hint(bias.input, KB_HINT));
  const kbRows = [kbTension.row, continuity.row, bias.row];
  const show = (row: HTMLElement, on: boolean): void => {
    if (row.hidden === on) row.hidden = !on;
  };
  return {
    rows: [alpha.row, ...kbRows],
    numeric: [
      { key: 'alpha', spec: { label: 'Alpha', ...LIMITS.alpha }, ctl: alpha },
      { key: 'kbTension', spec: { label: 'TCB tension', ...LIMITS.kbTension }, ctl: kbTension },
      { key: 'kbContinuity', spec: { label: 'Continuity', ...LIMITS.kbContinuity }, ctl: continuity },
      { key: 'kbBias', spec: { label: 'Bias', ...LIMITS.kbBias }, ctl: bias },
    ],
    showFor(kind) {
      show(alpha.row, kind === 'catmull-rom');
      for (const row of kbRows) show(row, kind === 'kochanek-bartels');
    },
  };
}

const POINT_FIELDS = [
  ['tension', 'Point tension'],
  ['continuity', 'Point continuity'],
  ['bias', 'Point bias'],
] as const satisfies readonly (readonly [keyof PointTcb, string])[];

/** The curve-wide setting each override stands in for. */
const CURVE_KEYS = { tension: 'kbTension', continuity: 'kbContinuity', bias: 'kbBias' } as const;

export interface PointTcbGroup {
  readonly element: HTMLFieldSetElement;
  /** Brings the group up to date with the document and the selection; touches the DOM only on change. */
  sync(force?: boolean): void;
}

/**
 * The "Selected point" group: shown for Kochanek–Bartels curves while a point is selected. Like the other
 * number fields, typed text commits on Enter or when the field is left (an empty field uses the curve's
 * value again), Escape puts the document's value back, and a run of arrow steps is one undo step; "Clear"
 * removes that override.
 * @param selected the selected point's index, or null.
 */
export function createPointTcbGroup(
  store: Store,
  selected: () => number | null,
  errors: FieldErrors,
  signal: AbortSignal,
): PointTcbGroup {
  const element = group('Selected point');
  element.hidden = true;
  const note = el('p', 'pl-hint', POINT_HINT);
  const fields: { key: keyof PointTcb; label: string; ctl: NumberControl; clear: HTMLButtonElement }[] = [];
  let shownIndex: number | null = null;
  let shownDoc: unknown = null;
  /** The fields holding typed text not committed yet: sync leaves them alone. */
  const typing = new Set<HTMLInputElement>();

  const commit = (index: number, patch: PointTcbPatch, merge?: string): void => {
    const edit = setPointTcb(store.doc, index, patch);
    if (edit.doc !== store.doc) store.commit(edit.doc, { change: edit.change, merge });
  };

  for (const [key, label] of POINT_FIELDS) {
    const ctl = numberControl({ label, ...LIMITS.pointTcb });
    const clear = el('button', 'pl-button pl-clear', 'Clear');
    clear.type = 'button';
    clear.setAttribute('aria-label', `Clear ${label}`);
    ctl.row.append(clear);
    fields.push({ key, label, ctl, clear });
    const spec = { label, ...LIMITS.pointTcb };
    const on = <K extends keyof HTMLElementEventMap>(type: K, run: (e: HTMLElementEventMap[K]) => void): void => {
      ctl.input.addEventListener(type, run, { signal });
    };
    /** Commits what the field holds (empty: the curve's value again); false, with a message, if refused. */
    const attempt = (index: number, merge?: string): boolean => {
      typing.delete(ctl.input);
      if (ctl.input.value.trim() === '' && !ctl.input.validity.badInput) {
        errors.clear(ctl.input);
        commit(index, { [key]: null }, merge);
        return true;
      }
      const r = validateNumber(ctl.input.value, spec, ctl.input.validity.badInput);
      if (!r.ok) {
        errors.set(ctl.input, r.message);
        return false;
      }
      errors.clear(ctl.input);
      commit(index, { [key]: r.value }, merge);
      errors.resolved();
      return true;
    };
    const revert = (): void => {
      typing.delete(ctl.input);
      errors.clear(ctl.input);
      view.sync(true);
    };
    // As every number field: typing commits on Enter or on leaving the field, the browser's steps at once.
    on('input', (e) => {
      const index = selected();
      if (index === null) return;
      if (e instanceof InputEvent) typing.add(ctl.input);
      else attempt(index, `point:${key}`);
    });
    on('keydown', (e) => {
      const index = selected();
      if (index === null) return;
      if (e.key === 'Enter') {
        store.endMerge();
        attempt(index);
      } else if (e.key === 'Escape' && (typing.has(ctl.input) || errors.has(ctl.input))) {
        e.preventDefault();
        e.stopPropagation();
        revert();
      }
    });
    on('blur', () => {
      store.endMerge();
      const index = selected();
      if (index === null || (!typing.has(ctl.input) && !errors.has(ctl.input))) return;
      if (!attempt(index)) {
        const message = errors.message(ctl.input) ?? '';
        revert();
        errors.note(`${message} ${label} stays ${ctl.input.value === '' ? 'the curve’s' : ctl.input.value}.`);
      }
    });
    clear.addEventListener(
      'click',
      () => {
        const index = selected();
        if (index === null) return;
        errors.clear(ctl.input);
        store.endMerge();
        commit(index, { [key]: null });
        store.endMerge();
      },
      { signal },
    );
  }
  element.append(...fields.map((f) => f.ctl.row), note);

  const view: PointTcbGroup = {
    element,
    sync(force = false) {
      const doc = store.doc;
      const index = selected();
      if (!force && index === shownIndex && doc === shownDoc) return;
      const indexChanged = index !== shownIndex;
      shownIndex = index;
      shownDoc = doc;
      const point = index === null ? undefined : doc.points[index];
      const on = doc.settings.kind === 'kochanek-bartels' && point !== undefined;
      if (element.hidden === on) element.hidden = !on;
      for (const f of fields) {
        if (!on || indexChanged || force) {
          errors.clear(f.ctl.input);
          typing.delete(f.ctl.input);
        }
        if (!on || typing.has(f.ctl.input) || errors.has(f.ctl.input)) continue; // keep what the user is typing
        const value = point.tcb?.[f.key];
        const text = value === undefined ? '' : String(value);
        if (f.ctl.input.value !== text && !(value !== undefined && Number(f.ctl.input.value) === value)) {
          f.ctl.input.value = text;
        }
        const curve = doc.settings[CURVE_KEYS[f.key]];
        const placeholder = `curve: ${curve}`;
        if (f.ctl.input.placeholder !== placeholder) f.ctl.input.placeholder = placeholder;
        const off = value === undefined;
        if (f.clear.disabled !== off) f.clear.disabled = off;
      }
    },
  };
  return view;
}
