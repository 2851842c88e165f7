// What the other folders use from the document: its types, the undo store and the pure edits.
export type {
  ControlPoint,
  HeadingConvention,
  PathDocument,
  PointTcb,
  Settings,
  SpriteAnchor,
  SpriteKind,
} from './types';
export { DEFAULT_SETTINGS, EMPTY_DOCUMENT, HEADING_CONVENTIONS, LIMITS, SPRITE_ANCHORS, SPRITE_KINDS } from './types';
export { checkNumber, requirement, type NumberRange, type NumberSpec } from './checkNumber';
export type { Change, CommitOptions, Listener, Store } from './store';
export { createStore, HISTORY_LIMIT } from './store';
export type { Edit } from './edits';
export { clearPoints, setSettings } from './edits';
export { addPoint, deletePoint, insertPoint, movePoint, setPointTcb, type PointTcbPatch } from './pointEdits';
export { formatBytes, overSizeLimit, serialize, MAX_DOCUMENT_BYTES } from './serialize';
// The reader (parseDocument in ./schema, with ./validate, and ./restoreSaved) is not exported here: it is a
// chunk of its own, which the modules that read documents import directly.
export type { ParseResult } from './validate';
export { readSaved, startAutosave, AUTOSAVE_KEY, type Autosave, type Saved, type StorageLike } from './autosave';
export { shareData, withoutShareData } from './shareHash';
