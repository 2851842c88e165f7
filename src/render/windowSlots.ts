// The four points of a segment's window, W₀ … W₃, each with its colour: the same in the canvas overlay, the
// basis-function plot and the math view's tables and legend.

/** Each window slot's colour and the colour's name (for the legend's text). */
export const WINDOW_SLOTS = [
  { colour: '#b42318', name: 'red' },
  { colour: '#1d4ed8', name: 'blue' },
  { colour: '#047857', name: 'green' },
  { colour: '#7c3aed', name: 'purple' },
] as const;

export const WINDOW_COLOURS = WINDOW_SLOTS.map((s) => s.colour);
