import { checkNumber, requirement, type NumberSpec } from '../document';

export type FieldResult = { ok: true; value: number } | { ok: false; message: string };

// A plain decimal as people type it: no hex, no "Infinity", no surrounding junk.
const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;

/**
 * Parses what the user typed into a numeric field and checks it with checkNumber. `badInput` is the
 * browser's own verdict (`input.validity.badInput`) for text it refuses to hand over as a value, such as
 * "1e". On failure the message names the field and what it accepts, ready to show as is.
 */
export function validateNumber(raw: string, spec: NumberSpec, badInput = false): FieldResult {
  const text = raw.trim();
  if (badInput || (text !== '' && !DECIMAL.test(text))) {
    return { ok: false, message: `${spec.label} must be ${requirement(spec)}.` };
  }
  if (text === '') {
    return { ok: false, message: `${spec.label} is empty: enter ${requirement(spec)}.` };
  }
  const value = Number(text);
  const wrong = checkNumber(value, spec, text);
  if (wrong !== undefined) return { ok: false, message: wrong };
  // -0 and +0 are the same setting.
  return { ok: true, value: value === 0 ? 0 : value };
}

/**
 * Checks that two parameters are in order (k1 ≤ k2, t1 ≤ t2). Returns undefined when they are,
 * else a message naming both fields.
 */
export function orderMessage(lowLabel: string, low: number, highLabel: string, high: number): string | undefined {
  if (low <= high) return undefined;
  return `${lowLabel} must not be greater than ${highLabel}: choose ${lowLabel} ≤ ${highLabel} (now ${low} > ${high}).`;
}
