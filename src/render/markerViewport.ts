import type { WorldRect } from '../path';
import type { View } from '../view';
import { THEME } from './theme';

/**
 * Widening of the canvas's world rectangle, CSS px: a marker centred this far outside the canvas leaves
 * no pixel on it, even drawn at twice the size (lecture mode), with room for the curve between samples.
 */
const MARGIN = 4 * THEME.selectedRadius;

let last: { view: View; width: number; height: number; rect: WorldRect } | null = null;

/**
 * The part of the world a canvas of width × height CSS px shows through `view`, widened by MARGIN: where
 * the markers must be current while a drag defers the others (PathModel.setViewport). The same record
 * while view and size stay the same, so that asking every frame costs a comparison.
 */
export function markerViewport(view: View, width: number, height: number): WorldRect {
  if (last?.view === view && last.width === width && last.height === height) return last.rect;
  const m = MARGIN / view.scale;
  const rect: WorldRect = {
    left: -view.offsetX / view.scale - m,
    top: -view.offsetY / view.scale - m,
    right: (width - view.offsetX) / view.scale + m,
    bottom: (height - view.offsetY) / view.scale + m,
  };
  last = { view, width, height, rect };
  return rect;
}
