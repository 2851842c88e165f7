import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { distanceFraction, inverseDistanceFraction, validateProfile } from '../../src/motion/distanceFraction';
import type { Profile } from '../../src/motion/types';
import { expectClose } from '../helpers/close';
import { compositeGauss } from '../helpers/reference';

/**
 * Each profile's speed law as Parent (Computer Animation, ch. 3) states it, up to a constant: the test normalises
 * it by its own integral, so distanceFraction′ must equal law / ∫law.
 */
function lawOf(profile: Profile): (u: number) => number {
  switch (profile.kind) {
    case 'uniform':
      return () => 1;
    case 'accelerate':
      return (u) => Math.sin((Math.PI * u) / 2);
    case 'decelerate':
      return (u) => Math.cos((Math.PI * u) / 2);
    case 'ease-in-out':
      return (u) => Math.sin(Math.PI * u);
    case 'sine-pieces': {
      const { k1, k2 } = profile;
      // Rises as a quarter sine to 1 at k1, holds 1, falls as a quarter cosine to 0 at 1.
      return (u) =>
        u < k1 ? Math.sin((Math.PI / 2) * (u / k1)) : u <= k2 ? 1 : Math.cos((Math.PI / 2) * ((u - k2) / (1 - k2)));
    }
    case 'parabolic': {
      const { t1, t2 } = profile;
      // Linear ramp (constant acceleration) to 1 at t1, 1, linear ramp down to 0 at 1.
      return (u) => (u < t1 ? u / t1 : u <= t2 ? 1 : (1 - u) / (1 - t2));
    }
  }
}

const PROFILES: Profile[] = [
  { kind: 'uniform' },
  { kind: 'accelerate' },
  { kind: 'decelerate' },
  { kind: 'ease-in-out' },
  { kind: 'sine-pieces', k1: 0.2, k2: 0.7 },
  { kind: 'sine-pieces', k1: 0, k2: 0.5 },
  { kind: 'sine-pieces', k1: 0.4, k2: 0.4 },
  { kind: 'sine-pieces', k1: 0.3, k2: 1 },
  { kind: 'parabolic', t1: 0.25, t2: 0.75 },
  { kind: 'parabolic', t1: 0, t2: 0.6 },
  { kind: 'parabolic', t1: 0.5, t2: 0.5 },
  { kind: 'parabolic', t1: 0.1, t2: 1 },
];

const name = (p: Profile): string => JSON.stringify(p);
const H = 1e-6;
const rate = (p: Profile, u: number): number => (distanceFraction(p, u + H) - distanceFraction(p, u - H)) / (2 * H);

describe('distanceFraction', () => {
  it('rejects bad parameters with a RangeError saying what is wrong', () => {
    expect(() => {
      validateProfile({ kind: 'sine-pieces', k1: 0.8, k2: 0.2 });
    }).toThrow(/k1 ≤ k2/);
    expect(() => {
      validateProfile({ kind: 'sine-pieces', k1: -0.1, k2: 0.2 });
    }).toThrow(/k1 in \[0, 1\]/);
    expect(() => {
      validateProfile({ kind: 'parabolic', t1: 0.2, t2: 1.5 });
    }).toThrow(/t2 in \[0, 1\]/);
    expect(() => {
      validateProfile({ kind: 'parabolic', t1: Number.NaN, t2: 0.5 });
    }).toThrow(/t1/);
    expect(() => {
      validateProfile({ kind: 'warp' } as unknown as Profile);
    }).toThrow(/Unknown motion profile/);
    expect(() => distanceFraction({ kind: 'parabolic', t1: 0.9, t2: 0.1 }, 0.5)).toThrow(RangeError);
    expect(() => distanceFraction({ kind: 'uniform' }, Number.NaN)).toThrow(/NaN/);
  });

  it.each(PROFILES.map((p) => [name(p), p] as const))('%s is 0 at 0, 1 at 1 and clamps outside', (_, p) => {
    expectClose(distanceFraction(p, 0), 0, 1e-15);
    expectClose(distanceFraction(p, 1), 1, 1e-15);
    expect(distanceFraction(p, -2)).toBe(distanceFraction(p, 0));
    expect(distanceFraction(p, 3)).toBe(distanceFraction(p, 1));
  });

  it.each(PROFILES.map((p) => [name(p), p] as const))('%s is monotone', (_, p) => {
    let previous = 0;
    for (let k = 1; k <= 2000; k++) {
      const d = distanceFraction(p, k / 2000);
      expect(d).toBeGreaterThanOrEqual(previous);
      previous = d;
    }
  });

  it.each(PROFILES.map((p) => [name(p), p] as const))('%s has the derivative its law prescribes', (_, p) => {
    const law = lawOf(p);
    const total = compositeGauss(law, 0, 1, 200);
    for (let k = 1; k < 100; k++) {
      const u = k / 100 + 0.0031;
      expectClose(rate(p, u), law(u) / total, 1e-6, `speed at ${u}`);
    }
  });

  it('sine-pieces and parabolic have continuous speed at their breakpoints', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0.02, max: 0.98, noNaN: true }),
        fc.double({ min: 0.02, max: 0.98, noNaN: true }),
        fc.boolean(),
        (a, b, sine) => {
          const [lo, hi] = a <= b ? [a, b] : [b, a];
          const p: Profile = sine ? { kind: 'sine-pieces', k1: lo, k2: hi } : { kind: 'parabolic', t1: lo, t2: hi };
          for (const at of [lo, hi]) {
            // One-sided rates just left and right of the breakpoint agree.
            const left = (distanceFraction(p, at) - distanceFraction(p, at - 1e-7)) / 1e-7;
            const right = (distanceFraction(p, at + 1e-7) - distanceFraction(p, at)) / 1e-7;
            expect(Math.abs(left - right)).toBeLessThan(1e-5);
          }
        },
      ),
      { seed: 17, numRuns: 200 },
    );
  });

  it('the speed of the constant part is the peak: 2/(1 + t2 − t1) for parabolic, 1/f for sine-pieces', () => {
    expectClose(rate({ kind: 'parabolic', t1: 0.2, t2: 0.6 }, 0.4), 2 / 1.4, 1e-8);
    const f = (2 * 0.2) / Math.PI + 0.4 + (2 * 0.4) / Math.PI;
    expectClose(rate({ kind: 'sine-pieces', k1: 0.2, k2: 0.6 }, 0.4), 1 / f, 1e-8);
  });
});

describe('inverseDistanceFraction', () => {
  it('inverts every profile to 1e-12', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 0, max: PROFILES.length - 1 }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (i, u) => {
          const p = PROFILES[i]!;
          const d = distanceFraction(p, u);
          expectClose(distanceFraction(p, inverseDistanceFraction(p, d)), d, 1e-12);
        },
      ),
      { seed: 3, numRuns: 300 },
    );
  });

  it('clamps to [0, 1] and rejects NaN', () => {
    expect(inverseDistanceFraction({ kind: 'accelerate' }, -1)).toBe(0);
    expect(inverseDistanceFraction({ kind: 'accelerate' }, 2)).toBe(1);
    expect(() => inverseDistanceFraction({ kind: 'accelerate' }, Number.NaN)).toThrow(RangeError);
  });
});

describe('profile messages and parameters', () => {
  it('says exactly what is wrong, naming the profile and the parameter', () => {
    expect(() => {
      validateProfile({ kind: 'sine-pieces', k1: 0.8, k2: 0.2 });
    }).toThrow('The sine-pieces profile needs k1 ≤ k2, got k1 = 0.8 > k2 = 0.2.');
    expect(() => {
      validateProfile({ kind: 'parabolic', t1: 0.2, t2: 1.5 });
    }).toThrow('The parabolic profile needs t2 in [0, 1], got 1.5.');
    expect(() => {
      validateProfile({ kind: 'warp' } as unknown as Profile);
    }).toThrow('Unknown motion profile "warp".');
    expect(() => distanceFraction({ kind: 'uniform' }, Number.NaN)).toThrow(
      'The time fraction u must be a number in [0, 1], got NaN.',
    );
    expect(() => inverseDistanceFraction({ kind: 'accelerate' }, Number.NaN)).toThrow(
      'The distance fraction must be a number in [0, 1], got NaN.',
    );
  });

  it('rejects a parameter that is not a number, even one that compares like 0', () => {
    for (const bad of [null, '0.5', undefined]) {
      expect(() => {
        validateProfile({ kind: 'parabolic', t1: bad as unknown as number, t2: 0.5 });
      }).toThrow(`The parabolic profile needs t1 in [0, 1], got ${String(bad)}.`);
      expect(() => {
        validateProfile({ kind: 'sine-pieces', k1: 0.1, k2: bad as unknown as number });
      }).toThrow(`The sine-pieces profile needs k2 in [0, 1], got ${String(bad)}.`);
    }
  });

  it('accepts the ends of the parameter ranges, and equal parameters', () => {
    for (const [a, b] of [
      [0, 0],
      [0, 1],
      [1, 1],
      [0.5, 0.5],
    ] as const) {
      expect(() => {
        validateProfile({ kind: 'sine-pieces', k1: a, k2: b });
      }).not.toThrow();
      expect(() => {
        validateProfile({ kind: 'parabolic', t1: a, t2: b });
      }).not.toThrow();
    }
  });

  it('an unknown profile is refused by distanceFraction and inverseDistanceFraction alike', () => {
    const warp = { kind: 'warp' } as unknown as Profile;
    expect(() => distanceFraction(warp, 0.5)).toThrow('Unknown motion profile "warp".');
    expect(() => inverseDistanceFraction(warp, 0.5)).toThrow('Unknown motion profile "warp".');
  });

  it('worked values: the closed forms at u = 1/3', () => {
    const u = 1 / 3;
    expectClose(distanceFraction({ kind: 'uniform' }, u), u, 1e-15);
    expectClose(distanceFraction({ kind: 'accelerate' }, u), 1 - Math.cos(Math.PI / 6), 1e-15);
    expectClose(distanceFraction({ kind: 'decelerate' }, u), 0.5, 1e-15);
    expectClose(distanceFraction({ kind: 'ease-in-out' }, u), 0.25, 1e-15);
    // parabolic t1 = 0.5, t2 = 0.5: v₀ = 2, s = v₀u²/(2·t1) = 2u² before t1, symmetric after.
    expectClose(distanceFraction({ kind: 'parabolic', t1: 0.5, t2: 0.5 }, u), 2 * u * u, 1e-15);
    expectClose(distanceFraction({ kind: 'parabolic', t1: 0.5, t2: 0.5 }, 1 - u), 1 - 2 * u * u, 1e-15);
  });
});

describe('inverseDistanceFraction: the time it returns', () => {
  it('is the time fraction that covered the distance, within 1e-9, for every profile', () => {
    for (const p of PROFILES) {
      for (let k = 1; k < 10; k++) {
        const u = k / 10;
        expectClose(inverseDistanceFraction(p, distanceFraction(p, u)), u, 1e-9, `${name(p)} at ${u}`);
      }
    }
  });

  it('is exact at the ends and for the uniform profile', () => {
    for (const p of PROFILES) {
      expect(inverseDistanceFraction(p, 0)).toBe(0);
      expect(inverseDistanceFraction(p, 1)).toBe(1);
    }
    expect(inverseDistanceFraction({ kind: 'uniform' }, 0.3)).toBe(0.3);
  });
});
