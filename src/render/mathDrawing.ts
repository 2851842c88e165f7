// The math view's drawings, loaded with it on first use (see src/ui/mathToggle.ts): the overlay on the
// path canvas and the basis-functions plot.
export { drawMathOverlay, type MathOverlay } from './mathOverlay';
export { basisPlotRange, drawBasisMarker, drawBasisPlot } from './drawBasisPlot';
