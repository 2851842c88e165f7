/** What a numeric field accepts: its user-facing name, closed range and whether it takes whole numbers. */
export interface NumberSpec {
  /** The field's name as the user sees it, e.g. "Tension". */
  readonly label: string;
  readonly min: number;
  readonly max: number;
  /** Whole numbers only (Grain, Density). Default false. */
  readonly integer?: boolean;
  /** Unit appended to numbers in messages, e.g. "px/s". */
  readonly unit?: string;
}

export type FieldResult = { ok: true; value: number } | { ok: false; message: string };

// A plain decimal as people type it: no hex, no "Infinity", no surrounding junk.
const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;

/** "from 0 to 2 px/s", the range phrase every message uses. */
export function rangeText(spec: NumberSpec): string {
  const unit = spec.unit ? ` ${spec.unit}` : '';
  return `from ${spec.min} to ${spec.max}${unit}`;
}

/**
 * Parses what the user typed into a numeric field. `badInput` is the browser's own verdict
 * (`input.validity.badInput`) for text it refuses to hand over as a value, such as "1e".
 * On failure the message names the field and the allowed range, ready to show as is.
 */
export function validateNumber(raw: string, spec: NumberSpec, badInput = false): FieldResult {
  const text = raw.trim();
  const whole = spec.integer ? 'a whole number' : 'a number';
  if (badInput || (text !== '' && !DECIMAL.test(text))) {
    return { ok: false, message: `${spec.label} must be ${whole} ${rangeText(spec)}.` };
  }
  if (text === '') {
    return { ok: false, message: `${spec.label} is empty: enter ${whole} ${rangeText(spec)}.` };
  }
  const value = Number(text);
  if (!Number.isFinite(value) || value < spec.min || value > spec.max) {
    return { ok: false, message: `${spec.label} must be ${rangeText(spec)} (you entered ${text}).` };
  }
  if (spec.integer && !Number.isInteger(value)) {
    return { ok: false, message: `${spec.label} must be ${whole} ${rangeText(spec)} (you entered ${text}).` };
  }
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
