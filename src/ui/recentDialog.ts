// The Recent dialog: the kept versions (src/document/versions.ts), newest first, each with its time and
// point count; "Restore" makes one the document in one undoable step, "Download" saves its text as a
// file. A modal <dialog>: focus moves into it, Escape closes it, and focus goes back to the Recent button.
import './recent.css';
import { parseDocument } from '../document/schema';
import { listVersions, versionText, type VersionEntry } from '../document/versions';
import { el } from './controls';
import { downloadBlob } from './download';
import type { RecentOptions } from './recent';

/** A version's time as the list shows it: "16 Dec 2026, 16:02:11". */
export function versionTime(time: number): string {
  return new Date(time).toLocaleString([], { dateStyle: 'medium', timeStyle: 'medium' });
}

function button(label: string, name: string): HTMLButtonElement {
  const b = el('button', 'pl-button', label);
  b.type = 'button';
  b.setAttribute('aria-label', name);
  return b;
}

const pointsText = (n: number): string => `${n.toLocaleString('en-US')} point${n === 1 ? '' : 's'}`;

/** Opens the dialog next to `opener` (in its panel, for the panel's look) and lists the versions kept now. */
export function openRecentDialog(opener: HTMLButtonElement, options: RecentOptions): void {
  const dialog = el('dialog', 'pl-recent');
  const heading = el('h2', 'pl-recent-title', 'Recent versions');
  heading.id = 'pl-recent-title';
  dialog.setAttribute('aria-labelledby', heading.id);
  const close = el('button', 'pl-button', 'Close');
  close.type = 'button';
  const list = el('ul', 'pl-recent-list');
  const entries = listVersions(options.getStorage);
  const unfiled = options.unfiled();

  const item = (when: string, what: string, actions: HTMLButtonElement[]): void => {
    const li = el('li', 'pl-recent-item');
    const text = el('div', 'pl-recent-text');
    text.append(el('span', 'pl-recent-time', when), el('span', 'pl-recent-points', what));
    const buttons = el('div', 'pl-recent-buttons');
    buttons.append(...actions);
    li.append(text, buttons);
    list.append(li);
  };
  /** Saves a kept text as `pathlab-<what>-<its date>`: a version as JSON, an unreadable one as it is. */
  const download = (text: string, what: 'version' | 'autosave', time: number, readable: boolean): void => {
    try {
      downloadBlob(() => new Blob([text], { type: readable ? 'application/json' : 'text/plain' }), {
        what: readable ? what : `unreadable-${what}`,
        extension: readable ? 'json' : 'txt',
        date: new Date(time),
      });
    } catch (e) {
      options.say(e instanceof Error ? e.message : String(e), 'error');
    }
  };
  const gone = (): void => {
    options.say('That version is no longer in storage (another tab may have replaced it).', 'error');
  };

  if (unfiled !== null) {
    const dl = button('Download', 'Download the unreadable autosave');
    dl.addEventListener('click', () => {
      download(unfiled, 'autosave', Date.now(), false);
    });
    item('Autosave now in storage', 'cannot be read', [dl]);
  }
  for (const e of entries)
    item(versionTime(e.time), e.readable ? pointsText(e.points ?? 0) : 'cannot be read', actionsFor(e));

  function actionsFor(e: VersionEntry): HTMLButtonElement[] {
    const when = versionTime(e.time);
    const what = e.readable ? pointsText(e.points ?? 0) : 'unreadable';
    const dl = button('Download', `Download the version of ${when} (${what})`);
    dl.addEventListener('click', () => {
      const text = versionText(options.getStorage, e.id);
      if (text === null) gone();
      else download(text, 'version', e.time, e.readable);
    });
    if (!e.readable) return [dl];
    const restore = button('Restore', `Restore the version of ${when} (${what})`);
    restore.addEventListener('click', () => {
      const text = versionText(options.getStorage, e.id);
      if (text === null) {
        gone();
        return;
      }
      const result = parseDocument(text);
      if (!result.ok) {
        options.say(`That version cannot be restored: ${result.error} Your path is unchanged.`, 'error');
        return;
      }
      dialog.close();
      options.restore(result.doc, when);
    });
    return [restore, dl];
  }

  const empty = entries.length === 0 && unfiled === null;
  const intro = el(
    'p',
    'pl-recent-intro',
    empty
      ? 'Nothing is kept yet. When an import, a share link, an example or another tab replaces your path, it is kept here.'
      : 'Paths replaced by an import, a share link, an example, a restore or another tab, newest first (the last 20).',
  );
  const footer = el('div', 'pl-recent-footer');
  footer.append(close);
  dialog.append(heading, intro, ...(empty ? [] : [list]), footer);
  close.addEventListener('click', () => {
    dialog.close();
  });
  dialog.addEventListener('close', () => {
    dialog.remove();
    opener.focus();
  });
  (opener.closest('.pl-panel') ?? document.body).append(dialog);
  dialog.showModal();
}
