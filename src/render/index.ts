// What main.ts uses from render: state -> pixels on a 2D context.
export { setWorldTransform } from './context';
export {
  DOT_BUDGET,
  RASTER_SAMPLES,
  drawPath,
  drawSelection,
  pathLayers,
  useSnappedDots,
  type LiveRegion,
  type PathPicture,
} from './drawPath';
export { createStaticLayer, LIVE_POINTS, LIVE_UNDER, type StaticScene } from './staticLayer';
export { drawSprite, loadSprite, spriteReady } from './drawSprite';
export { drawKeyboardCursor } from './drawKeyboardCursor';
// The motion plots' drawing (./drawPlots) is a chunk of its own, imported by main.ts on first use.
export { pathPicture } from './pathPicture';
