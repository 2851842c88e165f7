import { describe, expect, it } from 'vitest';
import { inFirstStage } from '../../src/path/firstStage';
import { FIRST_STAGE_MATH } from '../../src/path/pathMath';
import { ARC_METHODS, SPLINE_KINDS } from '../../src/spline/types';

const POINTS = [
  { x: 0, y: 0 },
  { x: 40, y: 30 },
  { x: 90, y: -10 },
  { x: 140, y: 20 },
];

describe('the first stage', () => {
  it('says in first stage exactly the kinds the first-stage math builds', () => {
    for (const kind of SPLINE_KINDS) {
      const build = (): unknown => FIRST_STAGE_MATH.createSpline(POINTS, { kind, alpha: 0.5 });
      if (inFirstStage({ kind })) expect(build, kind).not.toThrow();
      else expect(build, kind).toThrow(RangeError);
    }
  });

  it('says in first stage exactly the arc-length methods the first-stage math measures with', () => {
    const spline = FIRST_STAGE_MATH.createSpline(POINTS, { kind: 'cardinal' });
    for (const method of ARC_METHODS) {
      const measure = (): unknown => FIRST_STAGE_MATH.parameterize(spline, { method });
      if (inFirstStage({ arcMethod: method })) expect(measure, method).not.toThrow();
      else expect(measure, method).toThrow(RangeError);
    }
    expect(inFirstStage({ arcMethod: 'gauss', kind: 'natural' })).toBe(false);
    expect(inFirstStage({ grain: 8 })).toBe(true);
  });
});
