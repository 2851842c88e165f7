/**
 * Whether the drawing is bounded by what is on the canvas: curve runs, polygon edges and control points
 * wholly off the canvas left out, and, beyond a budget, control points and markers drawn at screen
 * resolution (snappedDots.ts, drawMarkers.ts). Off only for the reference the picture tests compare with
 * (set through the test build's hook).
 */
export const screenBudget = { on: true };
