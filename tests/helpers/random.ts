/**
 * mulberry32: a small seeded pseudo-random generator for reproducible inputs outside fast-check (tests,
 * benchmarks, the persistence monkey). Returns a function giving numbers in [0, 1).
 * @param seed any number; only its low 32 bits matter.
 */
export function seededRandom(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
