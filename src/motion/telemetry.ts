/** Options of the speed telemetry. */
export interface TelemetryOptions {
  /** Length of the measuring window, ms (> 0); default 250. */
  windowMs?: number;
  /** A gap between samples longer than this (a hidden tab, a stall), ms, starts a new measurement; default 100. */
  gapMs?: number;
  /** Most samples kept (≥ 2); default 512, enough for a 250 ms window at 2 kHz. */
  capacity?: number;
}

/** Measured speed of a moving point from its recent positions. */
export interface Telemetry {
  /**
   * Records the point at time `timeMs` (ms, any monotonic clock), position (x, y) px. A sample older than
   * the last is ignored, one at the same time replaces it, and non-finite values are ignored.
   */
  record(timeMs: number, x: number, y: number): void;
  /**
   * Speed over the last window, px/s: the length of the polyline through the samples divided by the time
   * they span. 0 until two samples at different times exist.
   */
  speed(): number;
  /** Whether speed() is a measurement (two samples at different times) rather than the 0 placeholder. */
  readonly ready: boolean;
  /** Forgets every sample: call it when the point jumps (restart, a wrap to the start, a path edit). */
  reset(): void;
}

/**
 * The speed meter's samples as plain data: a ring buffer of (time ms, x px, y px), sample i of `count` at
 * index (head + i) % capacity. The functions below write only the record they are given.
 */
export interface TelemetryState {
  readonly windowMs: number;
  readonly gapMs: number;
  readonly ts: Float64Array;
  readonly xs: Float64Array;
  readonly ys: Float64Array;
  head: number;
  count: number;
}

/** An empty meter. @throws RangeError for a bad option, naming it. */
export function createTelemetryState(options: TelemetryOptions = {}): TelemetryState {
  const { windowMs = 250, gapMs = 100, capacity = 512 } = options;
  if (!(windowMs > 0)) throw new RangeError(`Telemetry window must be > 0 ms, got ${windowMs}`);
  if (!(gapMs > 0)) throw new RangeError(`Telemetry gap must be > 0 ms, got ${gapMs}`);
  if (!(capacity >= 2)) throw new RangeError(`Telemetry capacity must be at least 2, got ${capacity}`);
  const cap = Math.floor(capacity);
  return {
    windowMs,
    gapMs,
    ts: new Float64Array(cap),
    xs: new Float64Array(cap),
    ys: new Float64Array(cap),
    head: 0,
    count: 0,
  };
}

/** Copies `from`'s samples into `to` (same capacity). */
export function copyTelemetry(from: Readonly<TelemetryState>, to: TelemetryState): void {
  to.ts.set(from.ts);
  to.xs.set(from.xs);
  to.ys.set(from.ys);
  to.head = from.head;
  to.count = from.count;
}

const slot = (m: Readonly<TelemetryState>, i: number): number => (m.head + i) % m.ts.length;

/** See Telemetry.record. */
export function telemetryRecord(m: TelemetryState, timeMs: number, x: number, y: number): void {
  if (!Number.isFinite(timeMs) || !Number.isFinite(x) || !Number.isFinite(y)) return;
  const { ts, xs, ys } = m;
  const cap = ts.length;
  if (m.count > 0) {
    const last = slot(m, m.count - 1);
    const lastT = ts[last]!;
    if (timeMs < lastT) return;
    if (timeMs === lastT) {
      xs[last] = x;
      ys[last] = y;
      return;
    }
    if (timeMs - lastT > m.gapMs) m.count = 0;
  }
  if (m.count === cap) {
    m.head = (m.head + 1) % cap;
    m.count--;
  }
  const i = slot(m, m.count);
  ts[i] = timeMs;
  xs[i] = x;
  ys[i] = y;
  m.count++;
  // Drop samples older than needed: keep the newest one at or before the window start, so once the
  // meter is warm the samples span at least the full window.
  const start = timeMs - m.windowMs;
  while (m.count > 2 && ts[slot(m, 1)]! <= start) {
    m.head = (m.head + 1) % cap;
    m.count--;
  }
}

/** See Telemetry.speed. */
export function telemetrySpeed(m: Readonly<TelemetryState>): number {
  if (m.count < 2) return 0;
  const { ts, xs, ys } = m;
  const first = slot(m, 0);
  const span = ts[slot(m, m.count - 1)]! - ts[first]!;
  if (!(span > 0)) return 0;
  let length = 0;
  let px = xs[first]!;
  let py = ys[first]!;
  for (let k = 1; k < m.count; k++) {
    const i = slot(m, k);
    const x = xs[i]!;
    const y = ys[i]!;
    length += Math.hypot(x - px, y - py);
    px = x;
    py = y;
  }
  return (length / span) * 1000;
}

/** See Telemetry.ready. */
export function telemetryReady(m: Readonly<TelemetryState>): boolean {
  return m.count >= 2 && m.ts[slot(m, m.count - 1)]! > m.ts[slot(m, 0)]!;
}

/** Forgets every sample. */
export function telemetryReset(m: TelemetryState): void {
  m.head = 0;
  m.count = 0;
}

/**
 * Creates a speed meter that measures what the user sees: distance between the actual drawn positions over
 * a fixed time window, so it does not depend on the frame rate and shows a speed that varies when the
 * motion does (with arc-length parameterisation off) and holds constant when it does not.
 */
export function createTelemetry(options: TelemetryOptions = {}): Telemetry {
  const m = createTelemetryState(options);
  return {
    record: (timeMs, x, y) => {
      telemetryRecord(m, timeMs, x, y);
    },
    speed: () => telemetrySpeed(m),
    get ready() {
      return telemetryReady(m);
    },
    reset: () => {
      telemetryReset(m);
    },
  };
}
