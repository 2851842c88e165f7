import { describe, expect, it } from 'vitest';
import { createSpline } from '../../src/spline/createSpline';
import { parameterize, parameterizeSteps } from '../../src/spline/parameterize';
import { sampleEqualDistances } from '../../src/spline/sampleEqualDistances';
import { expectClose } from '../helpers/close';

/** A seeded wiggly path of `n` points. */
function path(n: number) {
  let seed = 7;
  const random = (): number => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
  return Array.from({ length: n }, (_, i) => ({ x: 40 * i + 30 * random(), y: 200 * random() }));
}

describe('sampling at equal distances in parts', () => {
  it('from = count writes nothing', () => {
    const arc = parameterize(createSpline(path(3), { kind: 'cardinal' }));
    const out = new Float64Array(4).fill(-1);
    sampleEqualDistances(arc, 1, 2, out, false, 2);
    expect([...out]).toEqual([-1, -1, -1, -1]);
  });

  it('a run split at any index writes what one sweep writes, within 1e-9 of the length', () => {
    const arc = parameterize(createSpline(path(40), { kind: 'cardinal' }));
    const count = 301;
    const step = arc.length / (count - 1);
    const whole = new Float64Array(2 * count);
    sampleEqualDistances(arc, step, count, whole, true);
    for (const cut of [1, 7, 150, 299, 300]) {
      const parts = new Float64Array(2 * count);
      sampleEqualDistances(arc, step, cut, parts, false);
      sampleEqualDistances(arc, step, count, parts, true, cut);
      // The first point after the cut is inverted afresh rather than from the one before: the same point to rounding.
      for (let i = 0; i < 2 * count; i++) expectClose(parts[i]!, whole[i]!, 1e-9 * arc.length, `coordinate ${i}`);
      expect([...parts.subarray(0, 2 * cut)]).toEqual([...whole.subarray(0, 2 * cut)]);
    }
  });

  it('parameterizeSteps builds the table parameterize builds, a step at a time', () => {
    const spline = createSpline(path(25), { kind: 'cardinal' });
    const steps = parameterizeSteps(spline, { method: 'gauss' }, 4);
    let yields = 0;
    let r = steps.next();
    while (!r.done) {
      yields++;
      r = steps.next();
    }
    expect(yields).toBe(Math.ceil(24 / 4));
    const reference = parameterize(spline, { method: 'gauss' });
    expect(r.value.length).toBe(reference.length);
    for (const s of [0, 1, reference.length / 3, reference.length]) expect(r.value.at(s)).toEqual(reference.at(s));
  });
});
