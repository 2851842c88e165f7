// What main.ts uses from render: state -> pixels on a 2D context.
export type { Ctx2D } from './context';
export { setScreenTransform, setWorldTransform } from './context';
export { drawGrid } from './drawGrid';
export {
  ALL_LAYERS,
  drawHint,
  drawPath,
  drawSelection,
  type LiveRegion,
  type PathLayers,
  type PathPart,
  type PathPicture,
} from './drawPath';
export { drawMarkers } from './drawMarkers';
export { dotStamp, type DotStamp } from './dotStamp';
export { createStaticLayer, type StaticLayer, type StaticScene } from './staticLayer';
export { THEME } from './theme';
export { exportSvg, type SvgExportOptions } from './exportSvg';
export { drawCar } from './car';
export { drawWalker } from './walker';
export { CAR_SIZE, drawSprite, WALKER_SIZE, type DrawSprite } from './drawSprite';
export { drawPlotsMarker, drawPlotsStatic, plotRanges } from './drawPlots';
export { pathPicture } from './pathPicture';
