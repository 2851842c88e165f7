// What the page needs only once its first frame is drawn, in one chunk that main.ts imports after that
// frame, once the page has loaded and the main thread is idle: the playback (the animation state and its
// step: the sprite is not shown before the first Play), the sprite's drawing, the live readouts and the
// motion plots, "Show math", the compare section, the File section with autosave, share links and Recent,
// the "Selected point" group, the control points' stamping at screen resolution, the path model's parts (a
// moved point, a large path, the other curve kinds and arc-length methods) and the examples' documents. The
// first frame needs none of it: the panel's lower sections are below the fold, the "Selected point" group is
// hidden until a point is selected, the restored document is opened before (src/ui/restoreAutosave.ts), one
// that needs the stamping or the model's parts has them loaded before (main.ts), and an example chosen
// meanwhile waits for this chunk.
export { createAnimationState, isAnimating, restartAnimation, setHidden, setPlaying, stepAnimation } from './motion';
export { EXAMPLES } from './document/examples';
export { MODEL_PARTS } from './path/modelParts';
export { drawSprite } from './render';
export { drawSnappedDots, prepareSnappedDots } from './render/snappedDots';
export { createAnimationView } from './ui/animationView';
export { setupCompare } from './ui/compareSection';
export { setupExportMotion } from './ui/exportMotion';
export { setupHeadingConvention } from './ui/headingConvention';
export { setupMathToggle } from './ui/mathToggle';
export { setupPersistence } from './ui/persistence';
export { setupPlots } from './ui/plots';
export { createPointTcbGroup } from './ui/pointTcbGroup';
