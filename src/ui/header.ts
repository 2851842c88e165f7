// The panel header: the page's title, the mascot, the "Help" button, and the toggle that folds the settings
// away on a phone (where the panel is a sheet below the canvas; panel.css shows the toggle only there). The
// title and the mascot are index.html's markup (the mascot is decoration: static markup costs the initial
// JavaScript nothing); the buttons are added here.
import { el } from './controls';
import { icon } from './icons';
import { onFirstUse } from './onFirstUse';

export interface Header {
  readonly element: HTMLElement;
  /** Opens the help sheet (loaded and built on first use). */
  openHelp(): void;
  /** The car plays (true) or stands (false): the mascot drives along while it plays. */
  setDriving(driving: boolean): void;
  /** Removes the buttons' listeners. */
  destroy(): void;
}

/**
 * Prepares `root`'s header (creating one with the title if index.html has none, then without the mascot) and
 * returns it.
 * The toggle collapses `body` by setting `is-collapsed` on `root`; `say` shows an error (the help sheet's
 * code failing to load).
 */
export function setupHeader(root: HTMLElement, body: HTMLElement, say: (text: string) => void): Header {
  let header = root.querySelector('header');
  if (!header) {
    header = el('header');
    header.append(el('h1', undefined, 'Pathlab'));
    root.prepend(header);
  }
  header.classList.add('pl-header');
  const toggle = el('button', 'pl-sheet-toggle');
  toggle.type = 'button';
  toggle.setAttribute('aria-expanded', 'true');
  toggle.setAttribute('aria-controls', body.id);
  toggle.append(el('span', 'pl-button-text', 'Settings'), icon('chevron'));
  const onToggle = (): void => {
    const open = toggle.getAttribute('aria-expanded') !== 'true';
    toggle.setAttribute('aria-expanded', String(open));
    root.classList.toggle('is-collapsed', !open);
  };
  toggle.addEventListener('click', onToggle);

  const help = el('button', 'pl-button pl-help-button');
  help.type = 'button';
  help.title = 'Help: gestures and shortcuts (?)';
  help.setAttribute('aria-haspopup', 'dialog');
  help.append(icon('help'), el('span', 'pl-button-text', 'Help'));
  let sheet: HTMLDialogElement | null = null;
  let destroyed = false;
  const loadHelp = onFirstUse(() => import('./help'), 'The help sheet', say);
  const openHelp = (): void => {
    if (sheet) {
      if (!sheet.open) sheet.showModal();
      return;
    }
    void loadHelp().then((help) => {
      if (!help || destroyed) return;
      if (!sheet) {
        sheet = help.createHelpSheet();
        document.body.append(sheet);
      }
      if (!sheet.open) sheet.showModal();
    });
  };
  help.addEventListener('click', openHelp);

  const mascot = header.querySelector('.pl-mascot');
  header.append(help, toggle);
  return {
    element: header,
    openHelp,
    setDriving(driving) {
      mascot?.classList.toggle('is-driving', driving);
    },
    destroy() {
      destroyed = true;
      toggle.removeEventListener('click', onToggle);
      help.removeEventListener('click', openHelp);
      sheet?.remove();
    },
  };
}
