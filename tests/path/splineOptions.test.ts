import { describe, expect, it } from 'vitest';
import { DEFAULT_SETTINGS } from '../../src/document/types';
import { sameCurve, splineOptions } from '../../src/path/splineOptions';

describe('splineOptions', () => {
  it('passes α and the curve-wide TCB values, and the points’ overrides for Kochanek–Bartels only', () => {
    const points = [
      { x: 0, y: 0 },
      { x: 1, y: 1, tcb: { bias: 0.5 } },
      { x: 2, y: 0 },
    ];
    const kb = { ...DEFAULT_SETTINGS, kind: 'kochanek-bartels' as const, kbTension: 0.25, alpha: 1 };
    const o = splineOptions(kb, points);
    expect(o).toMatchObject({ kind: 'kochanek-bartels', alpha: 1, kb: { tension: 0.25, continuity: 0, bias: 0 } });
    expect(o.tcb).toEqual([undefined, { bias: 0.5 }, undefined]);
    expect(splineOptions({ ...kb, kind: 'cardinal' }, points).tcb).toBeUndefined();
    expect(splineOptions(kb, [{ x: 0, y: 0 }]).tcb).toBeUndefined();
  });

  it('sameCurve tells apart every setting that shapes the curve', () => {
    const a = DEFAULT_SETTINGS;
    expect(sameCurve(a, { ...a, speed: 9 })).toBe(true);
    for (const patch of [{ alpha: 1 }, { kbTension: 0.5 }, { kbContinuity: 0.5 }, { kbBias: 0.5 }]) {
      expect(sameCurve(a, { ...a, ...patch })).toBe(false);
    }
  });
});
