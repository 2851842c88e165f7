/**
 * Whether a key event's target is a control that uses the keys itself (text and number fields, selects,
 * sliders, buttons, editable text), so the editor's shortcuts must not fire.
 * @param forTyping true: only controls that take typed text and their own undo (inputs, selects, text areas).
 */
export function isTypingTarget(target: EventTarget | null, forTyping = false): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (target.isContentEditable) return true;
  const tag = target.tagName;
  if (tag === 'INPUT' || tag === 'TEXTAREA' || tag === 'SELECT') return true;
  if (forTyping) return false;
  return tag === 'BUTTON' || tag === 'SUMMARY' || tag === 'A' || target.getAttribute('role') === 'slider';
}
