// The "Selected point" group of Kochanek–Bartels curves: the selected point's own tension, continuity and
// bias, each clearable, each change one undo step. Hidden until a point is selected, so it is built with the
// parts that come after the first frame (src/afterFirstFrame.ts).
import { LIMITS, setPointTcb, type PointTcb, type PointTcbPatch, type Store } from '../document';
import { el, group, numberControl, type NumberControl } from './controls';
import type { FieldErrors } from './fieldErrors';
import { validateNumber } from './validateNumber';

export const POINT_HINT = 'Overrides the curve’s values at this point; empty uses them.';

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
