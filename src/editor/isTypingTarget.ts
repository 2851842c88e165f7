/** Input types that take typed text and keep their own undo history. */
const TEXT_INPUT_TYPES: ReadonlySet<string> = new Set(['text', 'number', 'search', 'url', 'email', 'tel', 'password']);

/**
 * Whether a key event's target is a control that uses the keys itself, so the editor's shortcuts must not
 * fire.
 * @param forTyping false (default): any control that consumes arrows, Delete or Space itself (every input,
 *   select, text area, button, link, summary, slider, editable text) — the editor then leaves the key alone.
 *   true: only controls that take typed text and keep their own undo (text areas, editable text and
 *   text-like inputs: text, number, search, url, email, tel, password); checkboxes, ranges and selects are
 *   not, so Ctrl/Cmd+Z there undoes the document.
 */
export function isTypingTarget(target: EventTarget | null, forTyping = false): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (target.isContentEditable) return true;
  const tag = target.tagName;
  if (tag === 'TEXTAREA') return true;
  if (tag === 'INPUT') return !forTyping || TEXT_INPUT_TYPES.has((target as HTMLInputElement).type);
  if (forTyping) return false;
  return (
    tag === 'SELECT' || tag === 'BUTTON' || tag === 'SUMMARY' || tag === 'A' || target.getAttribute('role') === 'slider'
  );
}
