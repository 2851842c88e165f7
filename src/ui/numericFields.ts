// The live numeric fields: each number input (with its slider) and each profile parameter pair commits as
// the user types or drags, one undo step per typing run or drag, and only values that pass validateNumber.
import type { Settings } from '../document';
import type { FieldErrors } from './fieldErrors';
import { readPair, type ParamPair } from './profileParams';
import type { NumericField } from './settingsControls';
import { validateNumber } from './validateNumber';

export interface NumericFieldsDeps {
  readonly errors: FieldErrors;
  /** Commits a settings patch; commits with the same `merge` key make one undo step. */
  commit(patch: Partial<Settings>, merge: string): void;
  /** Ends the current undo step (the field or slider was left). */
  endMerge(): void;
  /** Aborting it removes every listener added here. */
  readonly signal: AbortSignal;
}

/** Adds the input and change listeners of `fields` and `pairs`. */
export function wireNumericFields(
  fields: readonly NumericField[],
  pairs: readonly ParamPair[],
  deps: NumericFieldsDeps,
): void {
  const { errors, signal } = deps;
  const endMerge = (): void => {
    deps.endMerge();
  };
  for (const f of fields) {
    const { input, slider } = f.ctl;
    input.addEventListener(
      'input',
      () => {
        const r = validateNumber(input.value, f.spec, input.validity.badInput);
        if (!r.ok) {
          errors.set(input, r.message);
          return;
        }
        errors.clear(input);
        if (slider) slider.value = String(r.value);
        deps.commit({ [f.key]: r.value }, `field:${f.key}`);
      },
      { signal },
    );
    input.addEventListener('change', endMerge, { signal });
    if (!slider) continue;
    slider.addEventListener(
      'input',
      () => {
        input.value = slider.value;
        errors.clear(input);
        deps.commit({ [f.key]: Number(slider.value) }, `slider:${f.key}`);
      },
      { signal },
    );
    slider.addEventListener('change', endMerge, { signal });
  }

  // A profile pair is committed only as a valid, ordered pair.
  for (const p of pairs) {
    for (const input of [p.low.input, p.high.input]) {
      input.addEventListener(
        'input',
        () => {
          const profile = readPair(p, input, errors);
          if (profile) deps.commit({ profile }, `field:${p.kind}`);
        },
        { signal },
      );
      input.addEventListener('change', endMerge, { signal });
    }
  }
}
