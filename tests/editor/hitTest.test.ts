import { describe, expect, it } from 'vitest';
import { EMPTY_DOCUMENT, type Settings } from '../../src/document/types';
import { hitPath, hitPoint, segmentSpan } from '../../src/editor/hitTest';
import { IDENTITY_VIEW, screen } from '../../src/view';
import { createSpline, sampleSpline } from '../../src/spline';

const settings = (patch: Partial<Settings> = {}): Settings => ({ ...EMPTY_DOCUMENT.settings, ...patch });
const pts = [
  { x: 0, y: 0 },
  { x: 100, y: 0 },
  { x: 200, y: 100 },
  { x: 300, y: 100 },
];
const samplesOf = (s: Settings): Float64Array =>
  sampleSpline(createSpline(pts, { kind: s.kind, tension: s.tension, closed: s.closed, ends: s.ends }), s.grain);

describe('hit testing', () => {
  it('no points: nothing is hit', () => {
    expect(hitPoint([], IDENTITY_VIEW, screen(0, 0), 10)).toBe(-1);
    expect(hitPath([], settings(), new Float64Array(0), IDENTITY_VIEW, screen(0, 0), 10)).toBeNull();
  });

  it('a point is hit within the radius, the nearest one wins', () => {
    expect(hitPoint(pts, IDENTITY_VIEW, screen(103, 4), 9)).toBe(1);
    expect(hitPoint(pts, IDENTITY_VIEW, screen(110, 0), 9)).toBe(-1);
    expect(hitPoint(pts, { scale: 2, offsetX: 0, offsetY: 0 }, screen(205, 0), 9)).toBe(1);
  });

  it('a click on a polygon edge inserts after the edge start', () => {
    const s = settings({ showCurve: false });
    const hit = hitPath(pts, s, samplesOf(s), IDENTITY_VIEW, screen(150, 52), 6);
    expect(hit?.index).toBe(2);
    expect(hit!.at.x).toBeCloseTo(151, 0);
  });

  it('a click on the curve inserts between the two points its segment joins', () => {
    const s = settings({ showPolygon: false });
    const samples = samplesOf(s);
    // The middle of cardinal segment 2 (from P2 to P3).
    const k = 2 * (2 * s.grain + s.grain / 2);
    const hit = hitPath(pts, s, samples, IDENTITY_VIEW, screen(samples[k]!, samples[k + 1]! + 2), 6);
    expect(hit?.index).toBe(3);
  });

  it('far from the path nothing is hit', () => {
    const s = settings();
    expect(hitPath(pts, s, samplesOf(s), IDENTITY_VIEW, screen(50, 300), 9)).toBeNull();
  });

  it('segment spans follow each kind’s windows', () => {
    expect(segmentSpan(4, settings(), 1)).toEqual([1, 2]);
    expect(segmentSpan(5, settings({ ends: 'none' }), 0)).toEqual([1, 2]);
    expect(segmentSpan(7, settings({ kind: 'bezier' }), 1)).toEqual([3, 6]);
    expect(segmentSpan(5, settings({ kind: 'bezier' }), 1)).toEqual([3, 4]);
    expect(segmentSpan(4, settings({ kind: 'bezier', closed: true }), 1)).toEqual([3, 4]);
  });
});
