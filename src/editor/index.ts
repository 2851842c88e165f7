// What main.ts (and the car and persistence wiring) use from the editor.
export { createEditorState, type EditorState } from './editorState';
export { hitPath, hitPoint, segmentSpan, type Insertion } from './hitTest';
export { isTypingTarget } from './isTypingTarget';
export { setupEditor, type Editor, type EditorDeps, type EditorModel } from './setupEditor';
