import { describe, expect, it } from 'vitest';
import { createSpline } from '../../src/spline/createSpline';
import { parameterize, reparameterize } from '../../src/spline/parameterize';
import { randomWalk } from '../helpers/cubicSpline';
import { foreignArc } from '../helpers/foreignArc';

const points = randomWalk(8, 5);
const a = createSpline(points, { kind: 'catmull-rom' });
const b = createSpline(
  points.map((p, i) => (i === 0 ? { x: p.x + 40, y: p.y - 30 } : p)),
  { kind: 'catmull-rom' },
);

describe('reparameterize: an empty range, and a previous table it did not make', () => {
  it('an empty range reuses every length, even when the spline differs and first is past the end', () => {
    const arc = parameterize(a);
    expect(reparameterize(arc, b, 0, -1).length).toBe(arc.length);
    expect(reparameterize(arc, b, 12, 3).length).toBe(arc.length);
  });

  it('a previous ArcLength that is not parameterize’s: the new spline parameterized in full', () => {
    const table = parameterize(a);
    const foreign = foreignArc(table);
    expect(reparameterize(foreign, b, 0, 1).length).toBe(parameterize(b).length);
  });
});
