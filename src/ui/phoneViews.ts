// On a phone the panel is a sheet below the canvas, too short for the settings and the motion figures at
// once: two buttons switch it between "Edit" (the settings) and "Motion" (the readouts and the plots, which
// then have the whole sheet). Shown only in the phone layout (panel.css); on a wide screen everything shows.
import { el } from './controls';

export const PHONE_VIEWS = ['edit', 'motion'] as const;
export type PhoneView = (typeof PHONE_VIEWS)[number];

const LABELS: Readonly<Record<PhoneView, string>> = { edit: 'Edit', motion: 'Motion' };

/** Builds the switch; the chosen view is `root.dataset.view`. */
export function createPhoneViews(root: HTMLElement, signal: AbortSignal): HTMLElement {
  const bar = el('div', 'pl-views');
  bar.setAttribute('role', 'group');
  bar.setAttribute('aria-label', 'Sheet shows');
  const buttons = PHONE_VIEWS.map((view) => {
    const b = el('button', 'pl-button pl-view', LABELS[view]);
    b.type = 'button';
    b.dataset.view = view;
    b.addEventListener(
      'click',
      () => {
        show(view);
      },
      { signal },
    );
    return b;
  });
  const show = (view: PhoneView): void => {
    root.dataset.view = view;
    for (const b of buttons) b.setAttribute('aria-pressed', String(b.dataset.view === view));
  };
  bar.append(...buttons);
  show('edit');
  return bar;
}
