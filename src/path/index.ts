// What the other folders use from the derived path: the geometry the document implies, recomputed in one
// place (the path store's commit) and read by the editor, the renderer, the animation and the panel.
export { createPathModel, type PathMath, type PathModel, type PathTimings } from './pathModel';
export { createPathStore, type PathStoreEvents } from './pathStore';
export { splineOptions } from './splineOptions';
export type { HiddenBox, WorldRect } from './visibleMarkers';
