import { describe, expect, it } from 'vitest';
import {
  copyTelemetry,
  createTelemetryState,
  telemetryReady,
  telemetryRecord,
  telemetryReset,
  telemetrySpeed,
  type TelemetryState,
} from '../../src/motion/telemetry';
import { expectClose } from '../helpers/close';

/** The kept sample times, oldest first. */
const times = (m: TelemetryState): number[] =>
  Array.from({ length: m.count }, (_, i) => m.ts[(m.head + i) % m.ts.length]!);

describe('telemetry state: options', () => {
  it('names the option it refuses and the value', () => {
    expect(() => createTelemetryState({ windowMs: 0 })).toThrow(
      new RangeError('Telemetry window must be > 0 ms, got 0'),
    );
    expect(() => createTelemetryState({ windowMs: Number.NaN })).toThrow(
      new RangeError('Telemetry window must be > 0 ms, got NaN'),
    );
    expect(() => createTelemetryState({ gapMs: 0 })).toThrow(new RangeError('Telemetry gap must be > 0 ms, got 0'));
    expect(() => createTelemetryState({ capacity: 1.5 })).toThrow(
      new RangeError('Telemetry capacity must be at least 2, got 1.5'),
    );
  });

  it('keeps its defaults (250 ms window, 100 ms gap, 512 samples) and floors the capacity', () => {
    const m = createTelemetryState();
    expect([m.windowMs, m.gapMs, m.ts.length, m.xs.length, m.ys.length, m.head, m.count]).toEqual([
      250, 100, 512, 512, 512, 0, 0,
    ]);
    expect(createTelemetryState({ capacity: 2 }).ts.length).toBe(2);
    expect(createTelemetryState({ capacity: 3.9 }).xs.length).toBe(3);
    const tiny = createTelemetryState({ windowMs: 1e-3, gapMs: 1e-3 });
    expect([tiny.windowMs, tiny.gapMs]).toEqual([1e-3, 1e-3]);
  });
});

describe('telemetry state: the samples it keeps', () => {
  it('a gap of exactly gapMs continues the measurement; a longer one starts again', () => {
    const m = createTelemetryState({ gapMs: 100, windowMs: 1000 });
    telemetryRecord(m, 0, 0, 0);
    telemetryRecord(m, 100, 10, 0);
    expect(times(m)).toEqual([0, 100]);
    telemetryRecord(m, 200.5, 20, 0);
    expect(times(m)).toEqual([200.5]);
    expect(telemetryReady(m)).toBe(false);
  });

  it('keeps the newest sample at or before the window start, dropping older ones', () => {
    const m = createTelemetryState({ windowMs: 250, gapMs: 200 });
    for (const t of [0, 125, 250]) telemetryRecord(m, t, t, 0);
    expect(times(m)).toEqual([0, 125, 250]);
    telemetryRecord(m, 375, 375, 0);
    // The window starts at 125: the sample at 125 is the newest at or before it, so 0 goes.
    expect(times(m)).toEqual([125, 250, 375]);
    telemetryRecord(m, 500, 500, 0);
    expect(times(m)).toEqual([250, 375, 500]);
  });

  it('never drops below two samples, however far apart', () => {
    const m = createTelemetryState({ windowMs: 10, gapMs: 1000 });
    telemetryRecord(m, 0, 0, 0);
    telemetryRecord(m, 500, 0, 50);
    expect(times(m)).toEqual([0, 500]);
    expectClose(telemetrySpeed(m), 100);
    expect(telemetryReady(m)).toBe(true);
  });

  it('a full ring drops the oldest sample and keeps measuring', () => {
    const m = createTelemetryState({ capacity: 3, windowMs: 1000, gapMs: 1000 });
    for (const t of [0, 10, 20, 30, 40]) telemetryRecord(m, t, 2 * t, 0);
    expect(times(m)).toEqual([20, 30, 40]);
    expect(m.count).toBe(3);
    expectClose(telemetrySpeed(m), 2000);
  });

  it('a sample at the time of the last replaces its position only', () => {
    const m = createTelemetryState();
    telemetryRecord(m, 0, 0, 0);
    telemetryRecord(m, 10, 1, 0);
    telemetryRecord(m, 10, 1, 2);
    expect(times(m)).toEqual([0, 10]);
    expectClose(telemetrySpeed(m), (Math.hypot(1, 2) / 10) * 1000);
  });

  it('ignores a non-finite x or y on its own', () => {
    const m = createTelemetryState();
    telemetryRecord(m, 0, 0, 0);
    telemetryRecord(m, 10, Infinity, 0);
    telemetryRecord(m, 10, 0, Number.NaN);
    expect(m.count).toBe(1);
  });

  it('measures the polyline through every sample, from the first at the ring’s head', () => {
    const m = createTelemetryState({ capacity: 4, windowMs: 1000, gapMs: 1000 });
    // Two samples wrap past the end of the ring: (0,0) → (3,4) → (3,0) → (0,0) after two that were dropped.
    for (const [t, x, y] of [
      [0, 50, 50],
      [5, 60, 60],
      [10, 0, 0],
      [20, 3, 4],
      [30, 3, 0],
      [40, 0, 0],
    ] as const) {
      telemetryRecord(m, t, x, y);
    }
    expect(times(m)).toEqual([10, 20, 30, 40]);
    expectClose(telemetrySpeed(m), ((5 + 4 + 3) / 30) * 1000);
    expect(telemetryReady(m)).toBe(true);
  });

  it('copy carries every sample and the ring position; reset forgets them', () => {
    const from = createTelemetryState({ capacity: 3 });
    for (const t of [0, 10, 20, 30]) telemetryRecord(from, t, t, -t);
    const to = createTelemetryState({ capacity: 3 });
    copyTelemetry(from, to);
    expect([to.head, to.count]).toEqual([from.head, from.count]);
    expect(Array.from(to.ts)).toEqual(Array.from(from.ts));
    expect(Array.from(to.xs)).toEqual(Array.from(from.xs));
    expect(Array.from(to.ys)).toEqual(Array.from(from.ys));
    expect(telemetrySpeed(to)).toBe(telemetrySpeed(from));
    telemetryReset(to);
    expect([to.head, to.count, telemetrySpeed(to), telemetryReady(to)]).toEqual([0, 0, 0, false]);
    expect(from.count).toBe(3);
  });
});
