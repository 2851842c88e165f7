// The pan/zoom view shared by the editor (input) and render (drawing): world and screen points, and the
// transforms between them.
export {
  allVisible,
  fitView,
  FIT_MARGIN,
  IDENTITY_VIEW,
  MAX_SCALE,
  MIN_SCALE,
  panBy,
  screen,
  toScreen,
  toWorld,
  world,
  zoomAbout,
  type ScreenPoint,
  type View,
  type WorldPoint,
} from './view';
