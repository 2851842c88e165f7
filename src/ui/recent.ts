// The "Recent" button: opens the dialog of kept versions, whose code loads on first use.
import type { PathDocument } from '../document';
import type { VersionStorage } from '../document/versions';

export interface RecentOptions {
  getStorage: () => VersionStorage;
  /** An unreadable autosave that could not be filed (still offered for download), or null. */
  unfiled: () => string | null;
  /** The user chose to restore `doc`, filed at `when` (as the list shows it). */
  restore(doc: PathDocument, when: string): void;
  /** Shows a message to the user. */
  say(text: string, level: 'error' | 'warning' | 'info'): void;
  signal: AbortSignal;
}

/** Wires `button` to open the Recent dialog. */
export function setupRecent(button: HTMLButtonElement, options: RecentOptions): void {
  const open = async (): Promise<void> => {
    try {
      const { openRecentDialog } = await import('./recentDialog');
      openRecentDialog(button, options);
    } catch (e) {
      options.say(`Recent could not be opened: ${e instanceof Error ? e.message : String(e)}`, 'error');
    }
  };
  button.addEventListener('click', () => void open(), { signal: options.signal });
}
