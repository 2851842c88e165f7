import { IDENTITY_VIEW, type View } from '../view';

/** What the editor shows beyond the document: the view and the selection. Not saved, not undone. */
export interface EditorState {
  view: View;
  /** Index of the selected control point, or null. */
  selected: number | null;
}

export function createEditorState(): EditorState {
  return { view: IDENTITY_VIEW, selected: null };
}
