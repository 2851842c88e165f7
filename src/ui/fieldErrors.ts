// Which fields hold bad input: each is marked aria-invalid, its message shows next to it (the element its
// aria-errormessage names), and the newest message shows in the alert; the alert clears once every field is
// fixed or a later edit went through (unless something else has replaced the message meanwhile).
import { el, uid } from './controls';
import type { MessageView } from './message';

export interface FieldErrors {
  /** Marks `input` invalid with `text`, shown next to it and in the alert. */
  set(input: HTMLInputElement, text: string): void;
  /** Unmarks `input` and removes its message; the alert clears when no field is left marked. */
  clear(input: HTMLInputElement): void;
  has(input: HTMLInputElement): boolean;
  /** The message `input` is marked with, if any. */
  message(input: HTMLInputElement): string | undefined;
  /** Shows `text` in the alert as the fields' message without marking a field (a value that was refused). */
  note(text: string): void;
  /** An edit went through: a note or a message no field still holds leaves the alert. */
  resolved(): void;
}

const OWNER = 'field';

/** The message next to `input`: a paragraph at the end of its row, made on first use. */
function inlineMessage(input: HTMLInputElement): HTMLParagraphElement {
  const id = input.dataset.errorId;
  const existing = id ? document.getElementById(id) : null;
  if (existing instanceof HTMLParagraphElement) return existing;
  const p = el('p', 'pl-field-error');
  p.id = uid('error');
  input.dataset.errorId = p.id;
  (input.closest('.pl-row') ?? input.parentElement)?.append(p);
  return p;
}

export function createFieldErrors(message: MessageView): FieldErrors {
  const errors = new Map<HTMLInputElement, string>();
  const refresh = (): void => {
    let newest: string | undefined;
    for (const m of errors.values()) newest = m;
    if (newest !== undefined) message.show(newest, 'error', OWNER);
    else if (message.owner === OWNER) message.show('', 'info', '');
  };
  return {
    set(input, text) {
      errors.delete(input); // re-insert, so it counts as the newest
      errors.set(input, text);
      const inline = inlineMessage(input);
      inline.textContent = text;
      inline.hidden = false;
      input.setAttribute('aria-invalid', 'true');
      input.setAttribute('aria-errormessage', inline.id);
      refresh();
    },
    clear(input) {
      if (!errors.delete(input)) return;
      input.removeAttribute('aria-invalid');
      input.removeAttribute('aria-errormessage');
      const inline = inlineMessage(input);
      inline.textContent = '';
      inline.hidden = true;
      refresh();
    },
    has: (input) => errors.has(input),
    message: (input) => errors.get(input),
    note(text) {
      message.show(text, 'error', OWNER);
    },
    resolved: refresh,
  };
}
