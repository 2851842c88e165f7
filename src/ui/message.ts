// The panel's one message area: a role="alert" element for errors, warnings and notes, with a dismiss button.
import { el } from './controls';
import { icon } from './icons';
import type { MessageLevel } from './panelTypes';

export interface MessageView {
  element: HTMLDivElement;
  /** The role="alert" element's id, for aria-errormessage. */
  alertId: string;
  /** Shows `text` (empty clears); `owner` tags who showed it, so that only they clear it. */
  show(text: string, level: MessageLevel, owner: string): void;
  /** Who showed the message now visible, or '' when none is. */
  readonly owner: string;
}

/**
 * Builds the message area; it stays in the DOM (live regions must exist before they speak). Aborting
 * `signal` removes the dismiss button's listener.
 */
export function createMessage(signal?: AbortSignal): MessageView {
  const element = el('div', 'pl-message is-empty');
  const alert = el('div', 'pl-message-text');
  alert.setAttribute('role', 'alert');
  alert.id = 'pl-alert';
  const dismiss = el('button', 'pl-message-dismiss');
  dismiss.type = 'button';
  dismiss.setAttribute('aria-label', 'Dismiss message');
  dismiss.title = 'Dismiss message';
  dismiss.append(icon('close'));
  element.append(alert, dismiss);
  let owner = '';

  const show = (text: string, level: MessageLevel, who: string): void => {
    owner = text ? who : '';
    element.dataset.level = level;
    element.classList.toggle('is-empty', text === '');
    if (alert.textContent !== text) alert.textContent = text;
  };
  dismiss.addEventListener(
    'click',
    () => {
      show('', 'info', '');
    },
    { signal },
  );

  return {
    element,
    alertId: alert.id,
    show,
    get owner() {
      return owner;
    },
  };
}
