// The fields of the newer curve kinds: "Alpha" for Catmull-Rom (α), "TCB tension", "Continuity" and "Bias"
// for Kochanek–Bartels (settings, committed by the panel's numeric fields like every other setting). The
// "Selected point" group with a point's own overrides is in pointTcbGroup.ts.
import './curveFields.css';
import { LIMITS } from '../document';
import type { SplineKind } from '../spline/types';
import { hint, numberControl } from './controls';
import type { NumericField } from './settingsControls';

export const ALPHA_HINT = 'Presets: 0 uniform, 0.5 centripetal (no cusps or loops), 1 chordal.';
export const KB_HINT = 'Each in [−1, 1]; all 0 is Catmull-Rom. Tension tightens, continuity −1 makes corners.';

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
