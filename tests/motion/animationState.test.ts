import { describe, expect, it } from 'vitest';
import { copyAnimationState, createAnimationState, type AnimationState } from '../../src/motion/animationState';
import { createClock } from '../../src/motion/clock';
import { createTelemetryState, telemetryRecord } from '../../src/motion/telemetry';

describe('animation state', () => {
  it('starts paused at the start with nothing shown, synced to nothing, no step measured', () => {
    const a = createAnimationState();
    expect(a).toEqual({
      clock: createClock(),
      started: false,
      shown: false,
      hidden: false,
      lastNow: Number.NaN,
      dt: 0,
      drivable: false,
      visible: false,
      pathVersion: -1,
      targetSpeed: Number.NaN,
      profile: null,
      loop: null,
      arcLength: null,
      motionVersion: 0,
      position: { x: 0, y: 0, tx: 0, ty: 0, distance: 0 },
      where: { segment: 0, u: 0 },
      heading: { heading: 0, angle: 0, mirrored: false, target: 0 },
      headingValid: false,
      pose: { x: 0, y: 0, angle: 0, mirrored: false, odometer: 0 },
      headingDeg: 0,
      lastFraction: 0,
      lastDirection: 1,
      measuredSpeed: 0,
      telemetry: createTelemetryState({ windowMs: 250 }),
      plotTime: 0,
    });
    expect(a.telemetry.windowMs).toBe(250);
  });

  it('two fresh states share no record', () => {
    const a = createAnimationState();
    const b = createAnimationState();
    a.pose.x = 5;
    a.position.x = 5;
    a.where.u = 0.5;
    a.heading.angle = 1;
    expect(b.pose.x).toBe(0);
    expect(b.position.x).toBe(0);
    expect(b.where.u).toBe(0);
    expect(b.heading.angle).toBe(0);
  });

  it('copy writes every field, nested records by value', () => {
    const from: AnimationState = {
      ...createAnimationState(),
      started: true,
      shown: true,
      hidden: true,
      lastNow: 1234.5,
      dt: 16,
      drivable: true,
      visible: true,
      pathVersion: 7,
      targetSpeed: 220,
      profile: { kind: 'ease-in-out' },
      loop: 'ping-pong',
      arcLength: false,
      motionVersion: 3,
      position: { x: 1, y: 2, tx: 3, ty: 4, distance: 5 },
      where: { segment: 2, u: 0.25 },
      heading: { heading: 0.5, angle: 0.6, mirrored: true, target: 0.7 },
      headingValid: true,
      pose: { x: 8, y: 9, angle: -1, mirrored: true, odometer: 40 },
      headingDeg: 28.6,
      lastFraction: 0.4,
      lastDirection: -1,
      measuredSpeed: 199,
      plotTime: 1.5,
    };
    Object.assign(from.clock, { playing: true, finished: true, timeFraction: 0.3, direction: -1, duration: 2000 });
    telemetryRecord(from.telemetry, 0, 0, 0);
    telemetryRecord(from.telemetry, 10, 3, 4);
    const to = createAnimationState();
    copyAnimationState(from, to);
    expect(to).toEqual(from);
    for (const key of ['clock', 'position', 'where', 'heading', 'pose', 'telemetry'] as const) {
      expect(to[key]).not.toBe(from[key]);
    }
    to.pose.x = -8;
    expect(from.pose.x).toBe(8);
  });
});
