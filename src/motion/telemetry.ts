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
 * Creates a speed meter that measures what the user sees: distance between the actual drawn positions over
 * a fixed time window, so it does not depend on the frame rate and shows a speed that varies when the
 * motion does (with arc-length parameterisation off) and holds constant when it does not.
 */
export function createTelemetry(options: TelemetryOptions = {}): Telemetry {
  const { windowMs = 250, gapMs = 100, capacity = 512 } = options;
  if (!(windowMs > 0)) throw new RangeError(`Telemetry window must be > 0 ms, got ${windowMs}`);
  if (!(gapMs > 0)) throw new RangeError(`Telemetry gap must be > 0 ms, got ${gapMs}`);
  if (!(capacity >= 2)) throw new RangeError(`Telemetry capacity must be at least 2, got ${capacity}`);
  const cap = Math.floor(capacity);
  // Ring buffer: sample i of `count` lives at (head + i) % cap.
  const ts = new Float64Array(cap);
  const xs = new Float64Array(cap);
  const ys = new Float64Array(cap);
  let head = 0;
  let count = 0;

  const at = (i: number): number => (head + i) % cap;

  return {
    record(timeMs, x, y) {
      if (!Number.isFinite(timeMs) || !Number.isFinite(x) || !Number.isFinite(y)) return;
      if (count > 0) {
        const last = at(count - 1);
        const lastT = ts[last]!;
        if (timeMs < lastT) return;
        if (timeMs === lastT) {
          xs[last] = x;
          ys[last] = y;
          return;
        }
        if (timeMs - lastT > gapMs) count = 0;
      }
      if (count === cap) {
        head = (head + 1) % cap;
        count--;
      }
      const i = at(count);
      ts[i] = timeMs;
      xs[i] = x;
      ys[i] = y;
      count++;
      // Drop samples older than needed: keep the newest one at or before the window start, so once the
      // meter is warm the samples span at least the full window.
      const start = timeMs - windowMs;
      while (count > 2 && ts[at(1)]! <= start) {
        head = (head + 1) % cap;
        count--;
      }
    },
    speed() {
      if (count < 2) return 0;
      const first = at(0);
      const span = ts[at(count - 1)]! - ts[first]!;
      if (!(span > 0)) return 0;
      let length = 0;
      let px = xs[first]!;
      let py = ys[first]!;
      for (let k = 1; k < count; k++) {
        const i = at(k);
        const x = xs[i]!;
        const y = ys[i]!;
        length += Math.hypot(x - px, y - py);
        px = x;
        py = y;
      }
      return (length / span) * 1000;
    },
    get ready() {
      return count >= 2 && ts[at(count - 1)]! > ts[at(0)]!;
    },
    reset() {
      head = 0;
      count = 0;
    },
  };
}
