// Keeping the user's work: autosave and restore, Import (file input and drop on the canvas), Export JSON /
// SVG / PNG, and share links. Every document that comes in goes through parseDocument first; a bad one
// only produces a message, and the current document stays exactly as it was.
import './persistence.css';
import {
  decodeShareHash,
  encodeShareHash,
  overSizeLimit,
  MAX_DOCUMENT_BYTES,
  parseDocument,
  restoreSaved,
  serialize,
  shareData,
  startAutosave,
  type Autosave,
  type PathDocument,
  type StorageLike,
  type Store,
} from '../document';
import { canvasPng, downloadBlob } from './download';
import { listenForFileDrops } from './fileDrops';
import { createFileSection } from './fileSection';
import type { Panel } from './panelTypes';

/** Links longer than this may be cut by chat apps and some browsers, characters. */
const LONG_LINK = 32_000;

export interface PersistenceOptions {
  /** The panel root (#panel): the File section is appended to its body (`.pl-body`), else to it. */
  root: HTMLElement;
  /** The store all commits go through. */
  store: Store;
  /** The editor canvas: exported as PNG, and a drop target for files. */
  canvas: HTMLCanvasElement;
  /** Where messages for the user go (the role="alert" element). */
  panel: Pick<Panel, 'showMessage'>;
  /** The document as SVG text, for Export SVG (src/render's exportSvg, loaded on first use by main.ts). */
  exportSvg: (doc: PathDocument) => Promise<string>;
  /** Called after a document came in from storage, a file or a link (e.g. to frame it in the view). */
  onLoad?: () => void;
  /** The storage to autosave to; default `window.localStorage` (read lazily: reading it can throw). */
  getStorage?: () => StorageLike;
}

export interface Persistence {
  autosave: Autosave;
  /** Resolves once a share link in the URL (if any) has been handled. */
  ready: Promise<void>;
  /** Opens JSON text as the document (an undoable commit); false, with a message, when it is invalid. */
  importText(text: string, source: string): boolean;
  /** Removes every listener the File section added and stops autosaving (a pending save is written first). */
  destroy(): void;
}

/**
 * Builds the File section (buttons "Export JSON", "Export SVG", "Export PNG", "Share link", the file
 * input "Import", a read-only "Share URL" box and an autosave status line), restores the autosaved
 * document, starts autosaving, and opens a share link in the URL (which takes precedence).
 *
 * Share links: opening one loads it as an undoable step over whatever was restored, so Undo brings back
 * the user's own work; then the hash is removed from the address bar, so a reload shows the user's
 * latest edits (autosaved) rather than the link's original state again. For the same reason "Share
 * link" writes the link to the clipboard and the Share URL box, not to the address bar.
 */
export function setupPersistence(options: PersistenceOptions): Persistence {
  const { store, canvas, panel, exportSvg } = options;
  const getStorage = options.getStorage ?? (() => window.localStorage);
  // One signal removes every listener added below.
  const listening = new AbortController();
  const signal = listening.signal;
  const say = (text: string, level: 'error' | 'warning' | 'info'): void => {
    panel.showMessage(text, level);
    // The File section sits low in a scrolling panel: bring the message into view, without animation.
    options.root.querySelector('[role="alert"]')?.scrollIntoView({ block: 'nearest' });
  };

  // --- DOM ------------------------------------------------------------------------------------------
  const fileSection = createFileSection();
  const { importInput, shareRow, shareOut, status } = fileSection;
  (options.root.querySelector('.pl-body') ?? options.root).append(fileSection.section);

  // --- Loading --------------------------------------------------------------------------------------
  /** Commits `doc` as the document; true when the store took it (the editor may refuse a document). */
  const load = (doc: PathDocument, undoable: boolean): boolean => {
    store.endMerge();
    store.commit(doc, { undoable, change: { kind: 'all' } });
    store.endMerge();
    if (store.doc !== doc) return false;
    options.onLoad?.();
    return true;
  };

  const importText = (text: string, source: string): boolean => {
    const result = parseDocument(text);
    if (!result.ok) {
      say(`${source} was not opened: ${result.error} Your path is unchanged.`, 'error');
      return false;
    }
    if (!load(result.doc, true)) return false;
    const n = result.doc.points.length;
    say(`Opened ${source}: ${n} point${n === 1 ? '' : 's'}. Undo brings back the previous path.`, 'info');
    return true;
  };

  const importFile = async (file: File): Promise<void> => {
    const source = `“${file.name}”`;
    if (file.size > MAX_DOCUMENT_BYTES) {
      say(`${source} was not opened: the file is ${overSizeLimit(file.size)}. Your path is unchanged.`, 'error');
      return;
    }
    let text: string;
    try {
      text = await file.text();
    } catch (e) {
      say(
        `${source} could not be read (${e instanceof Error ? e.message : String(e)}). Your path is unchanged.`,
        'error',
      );
      return;
    }
    importText(text, source);
  };

  // --- Autosave: restore first, then save every change ----------------------------------------------
  const setStatus = (warning: string | null): void => {
    // The warning's lead ("Autosave is off", "Autosave failed") stays visible after the alert is dismissed.
    status.textContent = warning
      ? `${warning.split(':')[0]}: use Export JSON to keep your work.`
      : 'Autosave on: your path is kept in this browser.';
    status.classList.toggle('is-warning', warning !== null);
    if (warning) say(warning, 'warning');
  };
  const restored = restoreSaved(getStorage);
  let restoredSomething = false;
  if (restored.kind === 'restored') restoredSomething = load(restored.doc, false);
  else if (restored.kind === 'corrupt') say(restored.message, 'warning');
  setStatus(restored.kind === 'unavailable' ? restored.message : null);
  const autosave = startAutosave(store, { getStorage, onStatus: setStatus });
  window.addEventListener(
    'pagehide',
    () => {
      autosave.flush();
    },
    { signal },
  );
  document.addEventListener(
    'visibilitychange',
    () => {
      if (document.visibilityState === 'hidden') autosave.flush();
    },
    { signal },
  );

  // --- Share links ----------------------------------------------------------------------------------
  const openHash = async (undoable: boolean): Promise<void> => {
    const hash = window.location.hash;
    if (shareData(hash) === null) return;
    const result = await decodeShareHash(hash);
    if (!result) return;
    if (!result.ok) {
      say(`${result.error} Your path is unchanged.`, 'error');
      return;
    }
    if (!load(result.doc, undoable)) return;
    const url = new URL(window.location.href);
    url.hash = '';
    history.replaceState(history.state, '', url.href.replace(/#$/, ''));
    const n = result.doc.points.length;
    say(
      `Opened a shared path: ${n} point${n === 1 ? '' : 's'}.${undoable ? ' Undo brings back your previous path.' : ''}`,
      'info',
    );
  };
  const ready = openHash(restoredSomething);
  window.addEventListener('hashchange', () => void openHash(true), { signal });

  const share = async (): Promise<void> => {
    const url = new URL(window.location.href);
    url.hash = (await encodeShareHash(store.doc)).slice(1);
    const link = url.href;
    shareOut.value = link;
    shareRow.hidden = false;
    let copied = false;
    try {
      await navigator.clipboard.writeText(link);
      copied = true;
    } catch {
      // Clipboard denied (permissions, insecure context): the Share URL box still has the link.
    }
    const long =
      link.length > LONG_LINK
        ? ` It is ${link.length.toLocaleString('en')} characters long; some apps cut links that long, so for a big path Export JSON is safer.`
        : '';
    say(
      copied
        ? `Share link copied to the clipboard.${long}`
        : `Copy the share link from the Share URL box (this page may not use the clipboard).${long}`,
      long ? 'warning' : 'info',
    );
  };
  fileSection.shareButton.addEventListener('click', () => void share(), { signal });
  shareOut.addEventListener(
    'focus',
    () => {
      shareOut.select();
    },
    { signal },
  );

  // --- Export ---------------------------------------------------------------------------------------
  fileSection.exportJson.addEventListener(
    'click',
    () => {
      downloadBlob(new Blob([serialize(store.doc, { pretty: true })], { type: 'application/json' }), 'pathlab.json');
    },
    { signal },
  );
  fileSection.exportSvg.addEventListener(
    'click',
    () => {
      exportSvg(store.doc).then(
        (svg) => {
          downloadBlob(new Blob([svg], { type: 'image/svg+xml' }), 'pathlab.svg');
        },
        (e: unknown) => {
          say(`The SVG could not be made: ${e instanceof Error ? e.message : String(e)}`, 'error');
        },
      );
    },
    { signal },
  );
  const savePng = async (): Promise<void> => {
    try {
      downloadBlob(await canvasPng(canvas), 'pathlab.png');
    } catch (e) {
      say(e instanceof Error ? e.message : String(e), 'error');
    }
  };
  fileSection.exportPng.addEventListener('click', () => void savePng(), { signal });

  // --- Import: the file input and dropping on the canvas ---------------------------------------------
  importInput.addEventListener(
    'change',
    () => {
      const file = importInput.files?.[0];
      importInput.value = ''; // choosing the same file again fires change again
      if (file) void importFile(file);
    },
    { signal },
  );
  listenForFileDrops(canvas, {
    onFile: (f) => void importFile(f),
    onMissed: () => {
      say('Drop the file on the canvas to open it.', 'info');
    },
    signal,
  });

  return {
    autosave,
    ready,
    importText,
    destroy() {
      listening.abort();
      autosave.flush();
      autosave.dispose();
    },
  };
}
