// A real EventTarget that keeps a ledger of its listeners, so a test can check that a destroy removed
// every listener a setup added, whether by removeEventListener or by aborting the signal it was added with.

interface Entry {
  readonly type: string;
  readonly listener: EventListenerOrEventListenerObject;
  readonly signal: AbortSignal | undefined;
  removed: boolean;
}

export class ListenerLedger extends EventTarget {
  private readonly entries: Entry[] = [];

  override addEventListener(
    type: string,
    listener: EventListenerOrEventListenerObject | null,
    options?: AddEventListenerOptions | boolean,
  ): void {
    super.addEventListener(type, listener, options);
    const signal = typeof options === 'object' ? options.signal : undefined;
    if (listener && !signal?.aborted) this.entries.push({ type, listener, signal, removed: false });
  }

  override removeEventListener(
    type: string,
    listener: EventListenerOrEventListenerObject | null,
    options?: EventListenerOptions | boolean,
  ): void {
    super.removeEventListener(type, listener, options);
    for (const e of this.entries) if (e.type === type && e.listener === listener) e.removed = true;
  }

  /** Every event type a listener was added for, in order. */
  get added(): string[] {
    return this.entries.map((e) => e.type);
  }

  /** The event types that still have a listener. */
  liveTypes(): string[] {
    return this.entries.filter((e) => !e.removed && !e.signal?.aborted).map((e) => e.type);
  }
}
