import type { Settings } from '../document/types';

/** Number of marker coordinates (x and y each count) a path of `segments` segments carries. */
export function markerCoordinates(settings: Settings, segments: number, closed: boolean): number {
  const total = settings.density * segments;
  if (total === 0) return 0;
  return 2 * (settings.arcLength && !closed ? total + 1 : total);
}
