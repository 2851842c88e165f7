/**
 * Whether a curve over `pointCount` points really closes: closed was asked for and there are at least three
 * points (two points or fewer have no area to enclose, so they stay open).
 * @param options anything with a `closed` flag: resolved spline options or the document's settings.
 */
export function isClosed(pointCount: number, options: { readonly closed: boolean }): boolean {
  return options.closed && pointCount >= 3;
}
