// What main.ts (and the car and persistence wiring) use from the editor.
export { createEditorState, type EditorState } from './editorState';
export { guardStore } from './guardStore';
export { hitPath, hitPoint, segmentSpan, type Insertion } from './hitTest';
export { isTypingTarget } from './isTypingTarget';
export {
  createPathModel,
  type ArcPosition,
  type ArcTable,
  type Parameterizer,
  type PathModel,
  type PathTimings,
} from './pathModel';
export { setupEditor, type Editor, type EditorDeps, type EditorModel } from './setupEditor';
