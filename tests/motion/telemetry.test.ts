import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createTelemetry } from '../../src/motion/telemetry';
import { expectClose } from '../helpers/close';

/** Feeds a point moving at `speed` px/s along direction `angle` at the given frame times (ms). */
function drive(times: readonly number[], speed: number, angle = 0, options = {}) {
  const t = createTelemetry(options);
  for (const ms of times) {
    const d = (speed * ms) / 1000;
    t.record(ms, 10 + d * Math.cos(angle), -5 + d * Math.sin(angle));
  }
  return t;
}

function frames(hz: number, seconds: number): number[] {
  const out: number[] = [];
  for (let k = 0; k <= hz * seconds; k++) out.push((k * 1000) / hz);
  return out;
}

describe('telemetry: degenerate input', () => {
  it('reads 0 and not ready with no samples', () => {
    const t = createTelemetry();
    expect(t.speed()).toBe(0);
    expect(t.ready).toBe(false);
  });

  it('reads 0 and not ready with one sample', () => {
    const t = createTelemetry();
    t.record(0, 3, 4);
    expect(t.speed()).toBe(0);
    expect(t.ready).toBe(false);
  });

  it('treats a second sample at the same time as a replacement, not a speed', () => {
    const t = createTelemetry();
    t.record(5, 0, 0);
    t.record(5, 100, 0);
    expect(t.ready).toBe(false);
    t.record(15, 101, 0);
    // Only the replaced point (100, 0) counts: 1 px in 10 ms.
    expectClose(t.speed(), 100, 1e-12);
  });

  it('ignores samples going back in time and non-finite values', () => {
    const t = createTelemetry();
    t.record(0, 0, 0);
    t.record(10, 1, 0);
    t.record(5, 500, 500);
    t.record(20, Number.NaN, 0);
    t.record(Number.POSITIVE_INFINITY, 3, 0);
    expectClose(t.speed(), 100, 1e-12);
  });

  it('rejects a window, gap or capacity a meter cannot work with', () => {
    expect(() => createTelemetry({ windowMs: 0 })).toThrow(RangeError);
    expect(() => createTelemetry({ gapMs: -1 })).toThrow(RangeError);
    expect(() => createTelemetry({ capacity: 1 })).toThrow(RangeError);
  });
});

describe('telemetry: measured speed', () => {
  it('measures a constant speed exactly at 30, 60 and 144 Hz', () => {
    for (const hz of [30, 60, 144]) {
      const t = drive(frames(hz, 2), 237, 0.7);
      expect(t.ready).toBe(true);
      expectClose(t.speed(), 237, 1e-9, `${hz} Hz`);
    }
  });

  it('does not depend on irregular frame intervals', () => {
    const times = [0];
    // Deterministic jitter: 7 to 33 ms frames.
    for (let k = 1; k < 120; k++) times.push(times[k - 1]! + 7 + ((k * 37) % 27));
    expectClose(drive(times, 150, -2).speed(), 150, 1e-9);
  });

  it('reflects only the last window after the speed changes', () => {
    const t = createTelemetry({ windowMs: 250 });
    let x = 0;
    for (let ms = 0; ms <= 1000; ms += 10) {
      t.record(ms, x, 0);
      x += ms < 500 ? 1 : 3; // 100 px/s, then 300 px/s
    }
    expectClose(t.speed(), 300, 1e-9);
  });

  it('keeps a full window of history once warm', () => {
    const t = createTelemetry({ windowMs: 250 });
    // 100 px/s for 1 s, then stopped for 100 ms: 150 ms of motion in the last 250 ms window.
    for (let ms = 0; ms <= 1000; ms += 10) t.record(ms, ms / 10, 0);
    for (let ms = 1010; ms <= 1100; ms += 10) t.record(ms, 100, 0);
    expectClose(t.speed(), (100 * 150) / 250, 1e-9);
  });

  it('falls to 0 one window after the point stops', () => {
    const t = createTelemetry({ windowMs: 250 });
    for (let ms = 0; ms <= 500; ms += 16) t.record(ms, ms, 0);
    expect(t.speed()).toBeGreaterThan(900);
    for (let ms = 516; ms <= 900; ms += 16) t.record(ms, 496, 0);
    expect(t.speed()).toBe(0);
    expect(t.ready).toBe(true);
  });

  it('measures the path travelled, not the straight line, on a curve', () => {
    // A circle of radius 100 at 2 rad/s: 200 px/s. Chords at 60 Hz shorten it by (h/R)²/24 ≈ 3e-5.
    const t = createTelemetry();
    for (let ms = 0; ms <= 2000; ms += 1000 / 60) {
      const a = (2 * ms) / 1000;
      t.record(ms, 100 * Math.cos(a), 100 * Math.sin(a));
    }
    expectClose(t.speed(), 200, 1e-4);
  });

  it('starts again after a gap longer than gapMs instead of averaging across it', () => {
    const t = createTelemetry({ gapMs: 100 });
    for (let ms = 0; ms <= 300; ms += 10) t.record(ms, ms / 10, 0);
    // The tab was hidden for 5 s; the point then moves at 50 px/s from somewhere else.
    t.record(5300, 1000, 0);
    expect(t.ready).toBe(false);
    t.record(5310, 1000.5, 0);
    expectClose(t.speed(), 50, 1e-9);
  });

  it('reset forgets every sample', () => {
    const t = drive(frames(60, 1), 80);
    t.reset();
    expect(t.ready).toBe(false);
    expect(t.speed()).toBe(0);
    t.record(2000, 0, 0);
    t.record(2010, 0, 2);
    expectClose(t.speed(), 200, 1e-12);
  });

  it('keeps measuring when the ring buffer is smaller than the window needs', () => {
    const t = createTelemetry({ windowMs: 250, capacity: 4 });
    for (let ms = 0; ms <= 1000; ms += 1) t.record(ms, ms * 0.2, 0);
    expectClose(t.speed(), 200, 1e-9);
  });

  it('measures any constant velocity at any frame rate (property)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 1, max: 5000, noNaN: true }),
        fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        fc.array(fc.double({ min: 1, max: 99, noNaN: true }), { minLength: 2, maxLength: 80 }),
        (speed, angle, steps) => {
          const times = [0];
          for (const s of steps) times.push(times[times.length - 1]! + s);
          const t = drive(times, speed, angle);
          expectClose(t.speed(), speed, 1e-9);
        },
      ),
      { seed: 5150, numRuns: 200 },
    );
  });
});
