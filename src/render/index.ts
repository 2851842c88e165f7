// What main.ts uses from render: state -> pixels on a 2D context.
export { setWorldTransform } from './context';
export { drawPath, drawSelection, type LiveRegion, type PathLayers, type PathPicture } from './drawPath';
export { createStaticLayer, type StaticScene } from './staticLayer';
export { drawSprite, loadSprite, spriteReady } from './drawSprite';
export { drawKeyboardCursor } from './drawKeyboardCursor';
export { drawPlotsMarker, drawPlotsStatic, plotRanges } from './drawPlots';
export { pathPicture } from './pathPicture';
