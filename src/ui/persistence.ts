// Keeping the user's work: autosave (the save is read and opened by restoreAutosave.ts), Import (file input and drop on the canvas), Export JSON /
// SVG / PNG, share links, and Recent (the versions kept). Every document that comes in goes through
// parseDocument first; a bad one only produces a message, and the current document stays exactly as it
// was. Whatever replaces the current document (an import, a link, an example, a restore, another tab's
// save) first files the current work in Recent, so closing the tab never loses it.
import './persistence.css';
import {
  serialize,
  shareData,
  startAutosave,
  withoutShareData,
  type Autosave,
  type PathDocument,
  type Store,
} from '../document';
import { NO_AUTOSAVE, storageWarning } from '../document/autosave';
import { AUTOSAVE_KEY } from '../document/savedText';
import type { Restored } from '../document/restoreSaved';
import { fileVersion, type VersionStorage } from '../document/versions';
import type { ExportName } from './download';
import type { FileActionContext } from './fileActions';
import { listenForFileDrops } from './fileDrops';
import { createFileSection } from './fileSection';
import { onFirstUse } from './onFirstUse';
import { listenForOtherTabs } from './otherTabListener';
import type { Panel } from './panelTypes';
import { setupRecent } from './recent';
import { whenIdleAfterLoad } from '../whenIdleAfterLoad';
import { loadedReader, loadReader, localStorageOf, openDocument } from './restoreAutosave';

type DownloadModule = typeof import('./download');

/**
 * The control points of a stored text, for its entry in Recent: as parseDocument reads them once the
 * reader has loaded; before that (the first moments after the page loaded), the length of its `points`
 * array, or null when it is not JSON with one.
 */
function pointsOf(text: string): number | null {
  const reader = loadedReader();
  if (reader) {
    const r = reader.restoreText(text);
    return r.kind === 'restored' ? r.doc.points.length : null;
  }
  try {
    const value: unknown = JSON.parse(text);
    const points = typeof value === 'object' && value !== null ? (value as { points?: unknown }).points : undefined;
    return Array.isArray(points) ? points.length : null;
  } catch {
    return null;
  }
}

export interface PersistenceOptions {
  /** The panel root (#panel): the File section is appended to its body (`.pl-body`), else to it. */
  root: HTMLElement;
  /** The store all commits go through. */
  store: Store;
  /** The editor canvas: exported as PNG, and a drop target for files. */
  canvas: HTMLCanvasElement;
  /** Where messages for the user go (the role="alert" element). */
  panel: Pick<Panel, 'showMessage' | 'messageOwner'>;
  /** The document as SVG text, for Export SVG (src/render's exportSvg, loaded on first use by main.ts). */
  exportSvg: (doc: PathDocument) => Promise<string>;
  /** Called after a document came in from storage, a file or a link (e.g. to frame it in the view). */
  onLoad?: () => void;
  /** The storage to autosave to; default `window.localStorage` (read lazily: reading it can throw). */
  getStorage?: () => VersionStorage;
  /** The autosaved document, as restoreAutosave read it from the same storage. */
  restored: Restored;
  /** Whether the store took the restored document (main.ts opens it before the first frame: openDocument). */
  restoredOpened: boolean;
  /**
   * What main.ts wrote under the autosave key in place of the restored text (on leaving the page before this
   * section was built, the page then shown again from the back/forward cache): this tab's own, as that was.
   */
  writtenBefore?: string | null;
}

export interface Persistence {
  autosave: Autosave;
  /** The File section, for other exports to add their controls to. */
  section: HTMLFieldSetElement;
  /** Resolves once a share link in the URL (if any) has been handled. */
  ready: Promise<void>;
  /** Opens JSON text as the document (an undoable commit); false, with a message, when it is invalid. */
  importText(text: string, source: string): Promise<boolean>;
  /** Opens a file as Import does (e.g. one dropped on the canvas before the File section was built). */
  importFile(file: File): void;
  /**
   * Files the current document in Recent (nothing when it has no points). Call it before replacing the
   * document by anything the user did not type (an example, say). Returns null when it is kept, else a
   * sentence for the user saying why not.
   */
  fileCurrentWork(): string | null;
  /**
   * Claims the document for a new arrival: an import or link still being read when another arrives is
   * abandoned. Returns a check that is true while this arrival is still the newest.
   */
  claim(): () => boolean;
  /** Removes every listener the File section added and stops autosaving (a pending save is written first). */
  destroy(): void;
}

/** The owner of the autosave's warning in the alert region: only its recovery clears it. */
const AUTOSAVE_WARNING = 'autosave';

/**
 * Builds the File section (buttons "Export JSON", "Export SVG", "Export PNG", "Share link", the file
 * input "Import", a read-only "Share URL" box and an autosave status line), says what became of the
 * autosaved document (opened, unreadable and kept aside, or unreadable storage), starts autosaving, and
 * opens a share link in the URL (which takes precedence).
 *
 * Share links: opening one loads it as an undoable step over whatever was restored, so Undo brings back
 * the user's own work; then the hash is removed from the address bar, so a reload shows the user's
 * latest edits (autosaved) rather than the link's original state again. For the same reason "Share
 * link" writes the link to the clipboard and the Share URL box, not to the address bar.
 */
export function setupPersistence(options: PersistenceOptions): Persistence {
  const { store, canvas, panel, exportSvg } = options;
  const getStorage = options.getStorage ?? localStorageOf;
  // One signal removes every listener added below.
  const listening = new AbortController();
  const signal = listening.signal;
  const say = (text: string, level: 'error' | 'warning' | 'info', owner?: string): void => {
    panel.showMessage(text, level, owner);
    // The File section sits low in a scrolling panel: bring the message into view, without animation.
    options.root.querySelector('[role="alert"]')?.scrollIntoView({ block: 'nearest' });
  };

  // --- DOM ------------------------------------------------------------------------------------------
  const fileSection = createFileSection();
  const { importInput, shareRow, shareOut, status } = fileSection;
  (options.root.querySelector('.pl-body') ?? options.root).append(fileSection.section);

  // --- Keeping versions -------------------------------------------------------------------------------
  const fileCurrentWork = (): string | null => {
    const doc = store.doc;
    if (doc.points.length === 0) return null;
    const kept = fileVersion(getStorage, serialize(doc), { points: doc.points.length });
    return kept.ok
      ? null
      : `Your previous path could not be kept in Recent (${kept.message}); Undo brings it back while this tab is open.`;
  };
  /** What to add to a message after filing: nothing when the previous work is kept. */
  const filed = (): string => {
    const why = fileCurrentWork();
    return why === null ? '' : ` ${why}`;
  };
  // The newest arrival wins: each import, link or load takes a ticket, and one that finishes reading after a
  // newer one was chosen is dropped.
  let newest = 0;
  const claim = (): (() => boolean) => {
    const ticket = ++newest;
    return () => ticket === newest;
  };

  // --- Loading --------------------------------------------------------------------------------------
  /** Commits `doc` as the document; true when the store took it (see openDocument). */
  const load = (doc: PathDocument, undoable: boolean): boolean => openDocument(store, doc, undoable, options.onLoad);

  // Import (a file chosen or dropped) and Share link: their code loads on first use.
  const loadActions = onFirstUse(
    () => import('./fileActions'),
    'The file import and share code',
    (text) => {
      say(text, 'error');
    },
  );
  const actionContext = (): FileActionContext => ({ store, say, claim, filed, load, shareOut, shareRow, loadShare });
  const importText = async (text: string, source: string): Promise<boolean> => {
    const actions = await loadActions();
    return actions ? actions.importText(text, source, actionContext()) : false;
  };
  const importFile = (file: File): void => {
    // The newest arrival wins from the moment it is chosen, not from when the code to read it has loaded.
    const current = claim();
    void loadActions().then((actions) => actions?.importFile(file, current, actionContext()));
  };

  // --- Autosave: restore first (an unreadable save is kept aside), then save every change ------------
  const setStatus = (warning: string | null): void => {
    // The warning's lead ("Autosave is off", "Autosave failed") stays visible after the alert is dismissed.
    status.textContent = warning
      ? `${warning.split(':')[0]}: use Export JSON to keep your work.`
      : 'Autosave on: your path is kept in this browser.';
    status.classList.toggle('is-warning', warning !== null);
    if (warning) say(warning, 'warning', AUTOSAVE_WARNING);
    // Saving works again: the warning goes too, unless another message has replaced it.
    else if (panel.messageOwner === AUTOSAVE_WARNING) panel.showMessage('', 'info');
  };
  const { restored } = options;
  let restoredSomething = false;
  /** The stored text this tab may overwrite, because it is this tab's or is kept elsewhere. */
  let savedText: string | null = null;
  /** Why this tab must not write at all, or null. */
  let off: string | null = null;
  /** An unreadable save that could not be filed in Recent: still offered for download. */
  let unfiled: string | null = null;
  if (restored.kind === 'restored') {
    restoredSomething = options.restoredOpened;
    savedText = options.writtenBefore ?? restored.text;
  } else if (restored.kind === 'corrupt') {
    const kept = fileVersion(getStorage, restored.text, { points: null });
    if (kept.ok) {
      savedText = restored.text;
      say(`${restored.message} The unreadable save is kept in Recent, where you can download it.`, 'warning');
    } else {
      unfiled = restored.text;
      off =
        `Autosave is off: the autosaved document cannot be read and could not be kept aside (${kept.message}), ` +
        'so Pathlab does not overwrite it. Open Recent to download it; use Export JSON to keep your work.';
    }
  } else if (restored.kind === 'none') {
    savedText = options.writtenBefore ?? null;
  } else {
    // Storage that cannot be read is never written: a save could overwrite work this tab never saw.
    off = 'error' in restored ? storageWarning(restored.error) : restored.message;
  }
  setStatus(off);
  // After the status, so the alert keeps the whole story rather than the status's part of it.
  if (restored.kind === 'corrupt' && unfiled !== null) say(`${restored.message} ${off ?? ''}`, 'warning');
  const autosave: Autosave =
    off === null
      ? startAutosave(store, {
          getStorage,
          onStatus: setStatus,
          savedText,
          keepForeign: (text) => {
            const kept = fileVersion(getStorage, text, { points: pointsOf(text) });
            return kept.ok
              ? null
              : `Autosave paused: another tab's save could not be kept in Recent (${kept.message}), so it was not overwritten. Use Export JSON to keep your work.`;
          },
        })
      : NO_AUTOSAVE;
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
  // Their encoder and decoder load when a link is opened or made.
  const loadShare = onFirstUse(
    () => import('../document/share'),
    'The share link code',
    (text) => {
      say(text, 'error');
    },
  );
  // The decoder is also fetched ahead, once the page is idle after loading: a chunk fetched just after a
  // long link was set is not run until the browser has finished with that URL (Chromium holds the fetched
  // script until its browser process, busy with the navigation, answers: seconds for a 1 MB link), so a
  // link opened later must find its decoder already loaded. Failing here is silent: opening a link loads
  // the decoder again, and says so if it cannot.
  whenIdleAfterLoad(() => {
    void import('../document/share').catch(() => undefined);
    // Another tab's save is counted by the reader (pointsOf): fetched ahead too, silently.
    void loadReader().catch(() => undefined);
  });
  const openHash = async (undoable: boolean): Promise<void> => {
    const hash = window.location.hash;
    if (shareData(hash) === null) return;
    const current = claim();
    const codec = await loadShare();
    if (!codec || !current()) return;
    const result = await codec.decodeShareHash(hash);
    if (!result || !current()) return;
    if (!result.ok) {
      say(`${result.error} Your path is unchanged.`, 'error');
      return;
    }
    const note = filed();
    if (!load(result.doc, undoable)) return;
    // Only the document leaves the address bar: anything else in the hash stays.
    const url = new URL(window.location.href);
    url.hash = withoutShareData(hash);
    history.replaceState(history.state, '', url.href.replace(/#$/, ''));
    const n = result.doc.points.length;
    say(
      `Opened a shared path: ${n} point${n === 1 ? '' : 's'}.${undoable ? ' Undo brings back your previous path.' : ''}${note}`,
      'info',
    );
  };
  // Undoable over restored work, and over edits made before this section was built (after the first frame).
  const ready = openHash(restoredSomething || store.canUndo);
  window.addEventListener('hashchange', () => void openHash(true), { signal });

  // --- Recent, and another tab's saves -------------------------------------------------------------
  setupRecent(fileSection.recentButton, {
    getStorage,
    unfiled: () => unfiled,
    restore: (doc, when) => {
      claim();
      const note = filed();
      if (!load(doc, true)) return;
      const n = doc.points.length;
      say(
        `Restored the version of ${when}: ${n} point${n === 1 ? '' : 's'}. Undo brings back the previous path.${note}`,
        'info',
      );
    },
    say,
    signal,
  });
  const otherTabSaved = listenForOtherTabs(
    fileSection.otherTab,
    {
      store,
      getStorage,
      onNewer: () => {
        fileSection.otherTab.row.scrollIntoView({ block: 'nearest' });
      },
      loadNewer: (doc) => {
        claim();
        const note = filed();
        if (!load(doc, true)) return;
        const n = doc.points.length;
        const yours = note === '' ? ' Yours is kept in Recent.' : note;
        say(`Loaded the other tab's version: ${n} point${n === 1 ? '' : 's'}. Undo brings back yours.${yours}`, 'info');
      },
      keepMine: (why) => {
        autosave.saveSoon();
        say(
          why === null
            ? "Kept your version; the other tab's is kept in Recent."
            : `Kept your version, but the other tab's could not be kept in Recent (${why}).`,
          why === null ? 'info' : 'warning',
        );
      },
      signal,
    },
    (text) => {
      say(text, 'error');
    },
  );
  // A save another tab made after this tab read its own (main.ts builds this section after the first frame)
  // fired its storage event before anyone listened: offered as if it came now.
  if (off === null) {
    let now: string | null = null;
    try {
      now = getStorage().getItem(AUTOSAVE_KEY);
    } catch {
      // Unreadable now: the next save says so.
    }
    if (now !== null && now !== savedText) otherTabSaved(now);
  }

  const share = async (): Promise<void> => {
    const doc = store.doc; // the document as it was when Share was pressed
    const actions = await loadActions();
    await actions?.share(doc, actionContext());
  };
  fileSection.shareButton.addEventListener('click', () => void share(), { signal });
  shareOut.addEventListener(
    'focus',
    () => {
      shareOut.select();
    },
    { signal },
  );

  // --- Export: the saving code (src/ui/download.ts) loads on the first click ------------------------
  /** Saves what `make` gives as `pathlab-<what>-<date>.<extension>`; a failure goes to the alert. */
  const save = async (name: ExportName, make: (d: DownloadModule) => Promise<Blob | (() => Blob)>): Promise<void> => {
    try {
      const d = await import('./download');
      d.downloadBlob(await make(d), name);
    } catch (e) {
      say(e instanceof Error ? e.message : String(e), 'error');
    }
  };
  const onClick = (b: HTMLButtonElement, name: ExportName, make: Parameters<typeof save>[1]): void => {
    b.addEventListener('click', () => void save(name, make), { signal });
  };
  onClick(fileSection.exportJson, { what: 'document', extension: 'json' }, () => {
    const text = serialize(store.doc, { pretty: true });
    return Promise.resolve(() => new Blob([text], { type: 'application/json' }));
  });
  onClick(fileSection.exportSvg, { what: 'path', extension: 'svg' }, async () => {
    let svg: string;
    try {
      svg = await exportSvg(store.doc);
    } catch (e) {
      throw new Error(`The SVG could not be made: ${e instanceof Error ? e.message : String(e)}`, { cause: e });
    }
    return () => new Blob([svg], { type: 'image/svg+xml' });
  });
  onClick(fileSection.exportPng, { what: 'picture', extension: 'png' }, (d) => d.canvasPng(canvas));

  // --- Import: the file input and dropping on the canvas ---------------------------------------------
  importInput.addEventListener(
    'change',
    () => {
      const file = importInput.files?.[0];
      importInput.value = ''; // choosing the same file again fires change again
      if (file) importFile(file);
    },
    { signal },
  );
  listenForFileDrops(canvas, {
    onFile: (f) => {
      importFile(f);
    },
    onMissed: () => {
      say('Drop the file on the canvas to open it.', 'info');
    },
    signal,
  });

  return {
    autosave,
    section: fileSection.section,
    ready,
    importText,
    importFile,
    fileCurrentWork,
    claim,
    destroy() {
      listening.abort();
      autosave.flush();
      autosave.dispose();
    },
  };
}
