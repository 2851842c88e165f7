// The one range check of numeric settings, shared by the panel's fields, the edits and the schema
// validator, so that every message about a number reads the same way:
// "Grain must be a whole number from 1 to 256 (got 300)."

/** What a numeric value may be: a closed range, whole numbers only or not, and the unit it is in. */
export interface NumberRange {
  readonly min: number;
  readonly max: number;
  /** Whole numbers only (Grain, Density). Default false. */
  readonly integer?: boolean;
  /** Unit appended to the range in messages, e.g. "px/s". */
  readonly unit?: string;
}

/** A numeric field as messages name it: "Tension", "settings.grain". */
export interface NumberSpec extends NumberRange {
  readonly label: string;
}

/** What the field accepts, as every message words it: "a whole number from 1 to 256", "a number from 1 to 5000 px/s". */
export function requirement(range: NumberRange): string {
  const unit = range.unit ? ` ${range.unit}` : '';
  return `${range.integer ? 'a whole number' : 'a number'} from ${range.min} to ${range.max}${unit}`;
}

/** True when `value` is finite, within [min, max] and, for a whole-number range, an integer. */
function inRange(value: number, range: NumberRange): boolean {
  return (
    Number.isFinite(value) && value >= range.min && value <= range.max && (!range.integer || Number.isInteger(value))
  );
}

/**
 * Checks `value` against `spec`. Returns undefined when it is allowed, else the message to show:
 * "<label> must be <requirement> (got <shown>)." `shown` is the value as the user wrote it (the typed
 * text, say "1e9"); it defaults to `String(value)`.
 */
export function checkNumber(value: number, spec: NumberSpec, shown: string = String(value)): string | undefined {
  if (inRange(value, spec)) return undefined;
  return `${spec.label} must be ${requirement(spec)} (got ${shown}).`;
}
