// Which fields hold bad input: each is marked aria-invalid, and the newest message shows in the alert;
// the alert clears once every field is fixed (unless something else has replaced the message meanwhile).
import type { MessageView } from './message';

export interface FieldErrors {
  set(input: HTMLInputElement, text: string): void;
  clear(input: HTMLInputElement): void;
  has(input: HTMLInputElement): boolean;
}

const OWNER = 'field';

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
      input.setAttribute('aria-invalid', 'true');
      input.setAttribute('aria-errormessage', message.alertId);
      refresh();
    },
    clear(input) {
      if (!errors.delete(input)) return;
      input.removeAttribute('aria-invalid');
      input.removeAttribute('aria-errormessage');
      refresh();
    },
    has: (input) => errors.has(input),
  };
}
