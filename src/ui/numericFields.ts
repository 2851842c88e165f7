// The numeric fields: each number input (with its slider) and each profile parameter pair. A typed value
// is committed only when the user says it is done — Enter, or leaving the field — never keystroke by
// keystroke; the browser's own steps (arrow keys, the spin buttons) and the slider commit at once. A slider
// drag, or a run of arrow-key steps on one control, is one undo step. A value validateNumber refuses is
// shown next to its field and in the alert and changes nothing; Escape, or leaving the field, puts the
// document's value back.
import type { Settings } from '../document';
import type { FieldErrors } from './fieldErrors';
import { readPair, type ParamPair } from './profileParams';
import type { NumericField } from './settingsControls';
import { validateNumber } from './validateNumber';

export interface NumericFieldsDeps {
  readonly errors: FieldErrors;
  /** Commits a settings patch; commits with the same `merge` key make one undo step. */
  commit(patch: Partial<Settings>, merge?: string): void;
  /** Ends the current undo step (the field or slider was left). */
  endMerge(): void;
  /** The document's settings now: what a field goes back to on Escape or when a refused value is left. */
  settings(): Settings;
  /** Aborting it removes every listener added here. */
  readonly signal: AbortSignal;
}

export interface NumericFields {
  /**
   * The inputs holding typed text that is not committed yet. The panel leaves them alone when the document
   * changes elsewhere, unless it rewrites every field (undo, redo, load); then it deletes them here.
   */
  readonly typing: Set<HTMLInputElement>;
}

/** A FieldErrors that only remembers the last message set: for checking a pair without showing anything. */
function createScratchErrors(): FieldErrors & { last: string } {
  const scratch = {
    last: '',
    set(_input: HTMLInputElement, text: string) {
      scratch.last = text;
    },
    clear: () => undefined,
    has: () => false,
    message: () => undefined,
    note: () => undefined,
    resolved: () => undefined,
  };
  return scratch;
}

/** Typing (and pasting, deleting) fires InputEvents; the browser's steps and a slider fire plain Events. */
function isTyping(e: Event): boolean {
  return e instanceof InputEvent;
}

/** Adds the listeners of `fields` and `pairs`; returns which inputs hold uncommitted text. */
export function wireNumericFields(
  fields: readonly NumericField[],
  pairs: readonly ParamPair[],
  deps: NumericFieldsDeps,
): NumericFields {
  const { errors, signal } = deps;
  const typing = new Set<HTMLInputElement>();
  const on = <K extends keyof HTMLElementEventMap>(
    target: HTMLElement,
    type: K,
    run: (e: HTMLElementEventMap[K]) => void,
  ): void => {
    target.addEventListener(type, run, { signal });
  };
  const endMerge = (): void => {
    deps.endMerge();
  };
  // Leaving a field with the pointer (a press on Undo, say) must not move what is being pressed: a message
  // that appears or goes changes the panel's layout, so it waits until the pointer is released.
  let pressed = false;
  let waiting: (() => void)[] = [];
  const afterPress = (run: () => void): void => {
    if (pressed) waiting.push(run);
    else run();
  };
  const release = (): void => {
    pressed = false;
    const runs = waiting;
    waiting = [];
    if (runs.length > 0) {
      setTimeout(() => {
        for (const r of runs) r();
      }, 0);
    }
  };
  window.addEventListener('pointerdown', () => (pressed = true), { capture: true, signal });
  window.addEventListener('pointerup', release, { capture: true, signal });
  window.addEventListener('pointercancel', release, { capture: true, signal });

  for (const f of fields) {
    const { input, slider } = f.ctl;
    const showDocument = (): void => {
      const value = String(deps.settings()[f.key]);
      input.value = value;
      if (slider) slider.value = value;
    };
    /** Commits what the field holds; false (with the field marked) when it is refused. */
    const attempt = (merge?: string): boolean => {
      const r = validateNumber(input.value, f.spec, input.validity.badInput);
      if (!r.ok) {
        errors.set(input, r.message);
        return false;
      }
      typing.delete(input);
      errors.clear(input);
      if (slider) slider.value = String(r.value);
      deps.commit({ [f.key]: r.value }, merge);
      errors.resolved();
      return true;
    };
    const revert = (): void => {
      typing.delete(input);
      errors.clear(input);
      showDocument();
    };

    on(input, 'input', (e) => {
      if (isTyping(e)) typing.add(input);
      else attempt(`step:${f.key}`);
    });
    on(input, 'keydown', (e) => {
      if (e.key === 'Enter') {
        endMerge();
        attempt();
      } else if (e.key === 'Escape' && (typing.has(input) || errors.has(input))) {
        e.preventDefault();
        revert();
      }
    });
    on(input, 'blur', () => {
      endMerge();
      if (!typing.has(input) && !errors.has(input)) return;
      const r = validateNumber(input.value, f.spec, input.validity.badInput);
      if (r.ok) {
        attempt();
        return;
      }
      // Refused: the field goes back to the document's value, and says why unless Enter already did.
      const said = errors.message(input) === r.message;
      typing.delete(input);
      showDocument();
      const text = `${r.message} ${f.spec.label} stays ${input.value}.`;
      afterPress(() => {
        errors.clear(input);
        if (!said) errors.note(text);
      });
    });

    if (!slider) continue;
    // A change event ends a drag, but keys fire one per press: a run of keys ends when the slider is left.
    let keys = false;
    on(slider, 'input', () => {
      typing.delete(input);
      errors.clear(input);
      input.value = slider.value;
      deps.commit({ [f.key]: Number(slider.value) }, `slider:${f.key}`);
      errors.resolved();
    });
    on(slider, 'keydown', () => {
      keys = true;
    });
    on(slider, 'pointerdown', () => {
      keys = false;
      endMerge();
    });
    on(slider, 'change', () => {
      if (!keys) endMerge();
    });
    on(slider, 'blur', () => {
      keys = false;
      endMerge();
    });
  }

  // A profile pair is committed only as a valid, ordered pair.
  for (const p of pairs) {
    const inputs = [p.low.input, p.high.input] as const;
    const attempt = (edited: HTMLInputElement, merge?: string): boolean => {
      const profile = readPair(p, edited, errors);
      if (!profile) return false;
      for (const i of inputs) typing.delete(i);
      deps.commit({ profile }, merge);
      errors.resolved();
      return true;
    };
    const revert = (): void => {
      const values = p.values(deps.settings().profile) ?? p.memory;
      inputs.forEach((i, k) => {
        typing.delete(i);
        errors.clear(i);
        i.value = String(values[k]);
      });
    };
    for (const input of inputs) {
      on(input, 'input', (e) => {
        if (isTyping(e)) typing.add(input);
        else attempt(input, `step:${p.kind}`);
      });
      on(input, 'keydown', (e) => {
        if (e.key === 'Enter') {
          endMerge();
          attempt(input);
        } else if (e.key === 'Escape' && inputs.some((i) => typing.has(i) || errors.has(i))) {
          e.preventDefault();
          revert();
        }
      });
      on(input, 'blur', () => {
        endMerge();
        if (!inputs.some((i) => typing.has(i) || errors.has(i))) return;
        // Checked as the pair without marking anything: a valid, ordered pair is committed.
        const scratch = createScratchErrors();
        if (readPair(p, input, scratch)) {
          attempt(input);
          return;
        }
        // Refused: both fields go back to the document's values, and say why unless Enter already did.
        const said = inputs.some((i) => errors.message(i) === scratch.last);
        const values = p.values(deps.settings().profile) ?? p.memory;
        inputs.forEach((i, k) => {
          typing.delete(i);
          i.value = String(values[k]);
        });
        const [low, high] = inputs.map((i) => `${i.labels?.[0]?.textContent ?? 'Value'} = ${i.value}`);
        const text = `${scratch.last} Kept ${low ?? ''} and ${high ?? ''}.`;
        afterPress(() => {
          for (const i of inputs) errors.clear(i);
          if (!said) errors.note(text);
        });
      });
    }
  }
  return { typing };
}
