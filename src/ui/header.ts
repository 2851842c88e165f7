// The panel header: the page's title, the mascot, and the toggle that folds the settings away on a phone
// (where the panel is a sheet below the canvas; panel.css shows the toggle only there).
import { el } from './controls';
import { icon } from './icons';
import { createMascot } from './mascot';

export interface Header {
  readonly element: HTMLElement;
  /** Removes the toggle's listener. */
  destroy(): void;
}

/**
 * Prepares `root`'s header (creating one with the title if index.html has none) and returns it.
 * The toggle collapses `body` by setting `is-collapsed` on `root`.
 */
export function setupHeader(root: HTMLElement, body: HTMLElement): Header {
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
  header.append(createMascot(), toggle);
  return {
    element: header,
    destroy() {
      toggle.removeEventListener('click', onToggle);
    },
  };
}
