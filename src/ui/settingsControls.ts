// The panel's three settings sections, Path, Drawing and Movement: every control with its label and hint,
// the selects built from the one list of each kind (SPLINE_KINDS, ENDS, ...).
import { LIMITS, SPRITE_ANCHORS, SPRITE_KINDS, type NumberSpec, type SpriteAnchor, type SpriteKind } from '../document';
import { LOOP_MODES, PROFILE_KINDS, type LoopMode, type ProfileKind } from '../motion/types';
import { ARC_METHODS, type ArcMethod } from '../spline/arcMethods';
import { ENDS, SPLINE_KINDS, type Ends, type SplineKind } from '../spline/types';
import {
  checkboxControl,
  el,
  group,
  hint,
  numberControl,
  selectControl,
  type NumberControl,
  type SelectControl,
} from './controls';
import {
  ARC_METHOD_LABELS,
  END_LABELS,
  LOOP_MODE_LABELS,
  PROFILE_KIND_LABELS,
  SPLINE_KIND_LABELS,
  SPRITE_ANCHOR_LABELS,
  SPRITE_KIND_LABELS,
} from './optionLabels';
import { createCurveSettingFields, type CurveSettingFields } from './curveFields';
import { createParamPairs, type ParamPair } from './profileParams';

export type NumericKey = 'tension' | 'grain' | 'density' | 'speed' | 'alpha' | 'kbTension' | 'kbContinuity' | 'kbBias';
export type CheckKey = 'closed' | 'showPolygon' | 'showMarkers' | 'showCurve' | 'arcLength';

/** A numeric setting's field: its number input (and slider) and what it accepts. */
export interface NumericField {
  readonly key: NumericKey;
  readonly spec: NumberSpec;
  readonly ctl: NumberControl;
}

export const TENSION_HINT = 'τ = 0: straight segments; 0.5: Catmull-Rom; higher swings wider.';
export const TENSION_OFF = 'Tension applies to Cardinal curves only.';
export const ENDS_HINT = 'How an open curve reaches its first and last points.';
export const ENDS_OFF_BEZIER = 'Bézier curves have no end rule.';
export const ENDS_OFF_CLOSED = 'A closed curve has no ends.';
export const ENDS_OFF_NATURAL = 'Natural cubic ends are straight (zero curvature): Ends do not apply.';

export interface SettingsControls {
  /** The sections, in panel order: Path, Drawing, Movement. */
  readonly groups: readonly HTMLFieldSetElement[];
  readonly kind: SelectControl<SplineKind>;
  readonly tension: NumberControl;
  readonly tensionHint: HTMLParagraphElement;
  readonly ends: SelectControl<Ends>;
  readonly endsHint: HTMLParagraphElement;
  /** Alpha and the Kochanek–Bartels fields, shown for their kinds. */
  readonly curveFields: CurveSettingFields;
  readonly arcMethod: SelectControl<ArcMethod>;
  readonly motion: SelectControl<ProfileKind>;
  readonly loop: SelectControl<LoopMode>;
  readonly sprite: SelectControl<SpriteKind>;
  readonly spriteAnchor: SelectControl<SpriteAnchor>;
  /** The profile parameter pairs, each hidden unless its profile is chosen. */
  readonly pairs: readonly ParamPair[];
  /** Tension, Grain, Density and Target speed. */
  readonly numeric: readonly NumericField[];
  /** The checkboxes and the setting each one shows. */
  readonly checks: readonly (readonly [HTMLInputElement, CheckKey])[];
}

/** Builds the Path, Drawing and Movement sections (not yet in the page). */
export function createSettingsControls(): SettingsControls {
  // --- curve
  const curveGroup = group('Path');
  const kind = selectControl('Curve', SPLINE_KINDS, SPLINE_KIND_LABELS);
  const tension = numberControl({ label: 'Tension', ...LIMITS.tension, slider: true });
  const tensionHint = hint(tension.input, TENSION_HINT);
  tension.row.append(tensionHint);
  const ends = selectControl('Ends', ENDS, END_LABELS);
  const endsHint = hint(ends.select, ENDS_HINT);
  ends.row.append(endsHint);
  const closed = checkboxControl('Closed');
  const curveFields = createCurveSettingFields();
  curveGroup.append(kind.row, tension.row, ...curveFields.rows, ends.row, closed.row);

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
  const arcMethod = selectControl('Arc-length method', ARC_METHODS, ARC_METHOD_LABELS);
  const speed = numberControl({ label: 'Target speed', ...LIMITS.speed, slider: true });
  const motion = selectControl('Motion', PROFILE_KINDS, PROFILE_KIND_LABELS);
  const pairs = createParamPairs();
  const loop = selectControl('Loop', LOOP_MODES, LOOP_MODE_LABELS);
  const sprite = selectControl('Sprite', SPRITE_KINDS, SPRITE_KIND_LABELS);
  motionGroup.append(arcLength.row, arcMethod.row, speed.row, motion.row, ...pairs.map((p) => p.row));
  const spriteAnchor = selectControl('Sprite anchor', SPRITE_ANCHORS, SPRITE_ANCHOR_LABELS);
  spriteAnchor.row.append(hint(spriteAnchor.select, 'Wheels or feet on the line, or the sprite centred on it.'));
  motionGroup.append(loop.row, sprite.row, spriteAnchor.row);

  const field = (key: NumericKey, label: string, ctl: NumberControl): NumericField => ({
    key,
    spec: { label, ...LIMITS[key] },
    ctl,
  });
  return {
    groups: [curveGroup, drawGroup, motionGroup],
    kind,
    tension,
    tensionHint,
    ends,
    endsHint,
    curveFields,
    arcMethod,
    motion,
    loop,
    sprite,
    spriteAnchor,
    pairs,
    numeric: [
      field('tension', 'Tension', tension),
      field('grain', 'Grain', grain),
      field('density', 'Density', density),
      field('speed', 'Target speed', speed),
      ...curveFields.numeric,
    ],
    checks: [
      [closed.input, 'closed'],
      [showPolygon.input, 'showPolygon'],
      [showMarkers.input, 'showMarkers'],
      [showCurve.input, 'showCurve'],
      [arcLength.input, 'arcLength'],
    ],
  };
}
