/**
 * The fewest samples to keep so that linear interpolation between kept samples stays within `tolerance` of
 * every sample: indices into (t, v), always the first and the last, in order. Greedy: from each kept
 * sample, the farthest next sample whose chord passes within `tolerance` of all the samples between (the
 * error is measured at the samples, so sample densely enough that the curve between samples is near its
 * chord). O(n · run) time.
 */
export function simplifyKeyframes(t: ArrayLike<number>, v: ArrayLike<number>, tolerance: number): number[] {
  const n = t.length;
  if (n === 0) return [];
  const kept = [0];
  let i = 0;
  while (i < n - 1) {
    let j = i + 1;
    // Extend while the chord i → j + 1 still fits every sample between.
    while (j + 1 < n && fits(t, v, i, j + 1, tolerance)) j++;
    kept.push(j);
    i = j;
  }
  return kept;
}

function fits(t: ArrayLike<number>, v: ArrayLike<number>, i: number, j: number, tolerance: number): boolean {
  const t0 = t[i]!;
  const v0 = v[i]!;
  const span = t[j]! - t0;
  const slope = span > 0 ? (v[j]! - v0) / span : 0;
  for (let k = i + 1; k < j; k++) {
    if (Math.abs(v0 + slope * (t[k]! - t0) - v[k]!) > tolerance) return false;
  }
  return true;
}
