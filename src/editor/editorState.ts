import type { Point } from '../spline/types';
import { IDENTITY_VIEW, type View } from '../view';

/** What the editor shows beyond the document: the view, the selection and the keyboard cursor. Not saved. */
export interface EditorState {
  view: View;
  /** Index of the selected control point, or null. */
  selected: number | null;
  /**
   * Where a point added from the keyboard goes, world px, or null while the canvas is not being used from
   * the keyboard. It follows the selected point.
   */
  cursor: Point | null;
}

export function createEditorState(): EditorState {
  return { view: IDENTITY_VIEW, selected: null, cursor: null };
}
