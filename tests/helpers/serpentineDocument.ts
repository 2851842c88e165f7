import { EMPTY_DOCUMENT, type PathDocument, type Settings } from '../../src/document/types';

/**
 * A serpentine of `n` points, 40 to a row, 12 px apart (n = 1,500 at density 4: 5,996 markers, beyond the
 * path model's deferral budget), with the default settings but `settings`.
 */
export function serpentine(n: number, settings: Partial<Settings> = {}): PathDocument {
  const points = [];
  for (let i = 0; i < n; i++) {
    const row = Math.floor(i / 40);
    const k = i % 40;
    const col = row % 2 === 0 ? k : 39 - k;
    points.push({ x: col * 12, y: row * 15 + (k % 2) * 4 });
  }
  return { points, settings: { ...EMPTY_DOCUMENT.settings, ...settings } };
}
