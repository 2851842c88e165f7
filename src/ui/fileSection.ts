// The File section's elements: the Import file input, the Export, Share and Recent buttons, the read-only
// Share URL box, the prompt shown when another tab saved, and the autosave status line. persistence.ts
// wires them.
import { el, group, uid } from './controls';

export interface FileSection {
  readonly section: HTMLFieldSetElement;
  readonly importInput: HTMLInputElement;
  readonly exportJson: HTMLButtonElement;
  readonly exportSvg: HTMLButtonElement;
  readonly exportPng: HTMLButtonElement;
  readonly shareButton: HTMLButtonElement;
  /** Opens the Recent dialog (the kept versions). */
  readonly recentButton: HTMLButtonElement;
  /** The prompt after another tab saved: its text and its two choices; hidden until then. */
  readonly otherTab: {
    readonly row: HTMLDivElement;
    readonly text: HTMLParagraphElement;
    readonly loadNewer: HTMLButtonElement;
    readonly keepMine: HTMLButtonElement;
  };
  /** The row of the Share URL box; hidden until a link is made. */
  readonly shareRow: HTMLDivElement;
  readonly shareOut: HTMLInputElement;
  /** The role="status" line saying whether autosave is on. */
  readonly status: HTMLParagraphElement;
}

function button(label: string): HTMLButtonElement {
  const b = el('button', 'pl-button', label);
  b.type = 'button';
  return b;
}

/** Builds the File section (not yet in the page). */
export function createFileSection(): FileSection {
  const section = group('File', 'pl-file');
  const exportJson = button('Export JSON');
  const exportSvg = button('Export SVG');
  const exportPng = button('Export PNG');
  const shareButton = button('Share link');
  const importLabel = el('label', 'pl-button pl-file-import');
  const importInput = el('input', 'pl-file-input');
  importInput.type = 'file';
  importInput.accept = '.json,application/json';
  importLabel.append(el('span', undefined, 'Import'), importInput);
  const buttons = el('div', 'pl-file-buttons');
  const recentButton = button('Recent');
  recentButton.setAttribute('aria-haspopup', 'dialog');
  buttons.append(importLabel, exportJson, exportSvg, exportPng, shareButton, recentButton);

  const otherRow = el('div', 'pl-file-other-tab');
  otherRow.setAttribute('role', 'group');
  otherRow.setAttribute('aria-label', 'Another tab saved');
  const otherText = el('p', 'pl-file-other-text');
  otherText.id = uid('other-tab');
  otherRow.setAttribute('aria-describedby', otherText.id);
  const loadNewer = button('Load newer');
  const keepMine = button('Keep mine');
  const otherButtons = el('div', 'pl-file-other-buttons');
  otherButtons.append(loadNewer, keepMine);
  otherRow.append(otherText, otherButtons);
  otherRow.hidden = true;

  const shareRow = el('div', 'pl-row pl-file-share');
  const shareOut = el('input', 'pl-file-share-url');
  shareOut.type = 'text';
  shareOut.readOnly = true;
  shareOut.id = uid('share');
  const shareLabel = el('label', 'pl-label', 'Share URL');
  shareLabel.htmlFor = shareOut.id;
  shareRow.append(shareLabel, shareOut);
  shareRow.hidden = true;

  const status = el('p', 'pl-hint pl-file-status');
  status.setAttribute('role', 'status');
  const hint = el('p', 'pl-hint', 'Or drop a .json file on the canvas.');
  section.append(otherRow, buttons, hint, shareRow, status);
  return {
    section,
    importInput,
    exportJson,
    exportSvg,
    exportPng,
    shareButton,
    recentButton,
    otherTab: { row: otherRow, text: otherText, loadNewer, keepMine },
    shareRow,
    shareOut,
    status,
  };
}
