import { CumulativeTable } from '../../src/spline/cumulativeTable';
import { parameterize } from '../../src/spline/parameterize';
import { polylineSpline } from './cubicSpline';

/** The Gauss arc table of the polyline through `points`, as the CumulativeTable parameterize builds. */
export function gaussTable(points: readonly { x: number; y: number }[]): CumulativeTable {
  const arc = parameterize(polylineSpline(points), { method: 'gauss' });
  if (!(arc instanceof CumulativeTable)) throw new Error('parameterize builds a CumulativeTable');
  return arc;
}

/** Counts the reads and writes of table.cumulative's entries from now on (through a Proxy on it). */
export function countCumulative(arc: CumulativeTable): { reads: number; writes: number[] } {
  const counter = { reads: 0, writes: [] as number[] };
  const cumulative = new Proxy(arc.cumulative, {
    get(target, key) {
      if (typeof key === 'string' && /^\d+$/.test(key)) counter.reads++;
      return Reflect.get(target, key) as unknown;
    },
    set(target, key, value) {
      if (typeof key === 'string' && /^\d+$/.test(key)) counter.writes.push(Number(key));
      return Reflect.set(target, key, value);
    },
  });
  Object.defineProperty(arc, 'cumulative', { value: cumulative });
  return counter;
}
