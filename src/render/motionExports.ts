// What the motion exports draw and write with, loaded on first use (a chunk of its own).
export { bezierPathData, curveBox } from './bezierPathData';
export { exportCssAnimation, type CssAnimation } from './exportCssAnimation';
export { keyframesCsv, keyframesJson } from './exportKeyframes';
export { exportSvgAnimation } from './exportSvgAnimation';
export { loadSprite } from './drawSprite';
export { SPRITE_BOX, spriteImage } from './spriteImage';
export { createVideoFrameCanvas, type VideoFrameCanvas } from './videoFrame';
export { pathPicture } from './pathPicture';
