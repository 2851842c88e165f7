/// <reference types="vite-plugin-pwa/vanillajs" />
import { registerSW } from 'virtual:pwa-register';
import './pwaPrompt.css';

/**
 * Registers the service worker (vite-plugin-pwa, prompt mode) and, when a new deployment's worker is
 * installed and waiting, shows "A new version is available" with a "Reload" button under `root`: the app
 * switches to the new version only when the user chooses to, never under them mid-edit.
 */
export function setupPwaPrompt(root: HTMLElement): void {
  const updateServiceWorker = registerSW({
    onNeedRefresh() {
      showPrompt(root, () => {
        // Activates the waiting worker, which then reloads the page (workbox-window's `controlling`).
        void updateServiceWorker(true);
      });
    },
  });
}

function showPrompt(root: HTMLElement, reload: () => void): void {
  if (root.querySelector('.update-prompt')) return;
  const prompt = document.createElement('div');
  prompt.className = 'update-prompt';
  prompt.setAttribute('role', 'status');
  const text = document.createElement('span');
  text.textContent = 'A new version is available';
  const button = document.createElement('button');
  button.type = 'button';
  button.textContent = 'Reload';
  button.addEventListener('click', () => {
    button.disabled = true;
    reload();
  });
  prompt.append(text, button);
  root.append(prompt);
}
