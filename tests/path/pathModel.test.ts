import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { setSettings } from '../../src/document/edits';
import { movePoint } from '../../src/document/pointEdits';
import { EMPTY_DOCUMENT, type PathDocument, type Settings } from '../../src/document/types';
import { createPathModel } from '../../src/path/pathModel';
import { expectClose } from '../helpers/close';
import { SPLINE_KINDS } from '../../src/spline/types';
import { MODEL_PARTS } from '../../src/path/modelParts';
import { FULL_MATH as math } from '../helpers/fullMath';
import { FIRST_STAGE_MATH } from '../../src/path/pathMath';
import { NO_SEGMENTS } from '../../src/spline/noSegments';

const docOf = (points: { x: number; y: number }[], settings: Partial<Settings> = {}): PathDocument => ({
  points,
  settings: { ...EMPTY_DOCUMENT.settings, ...settings },
});

function expectArraysClose(a: Float64Array, b: Float64Array, tol: number, what: string): void {
  expect(a.length, `${what} length`).toBe(b.length);
  for (let i = 0; i < a.length; i++) expectClose(a[i]!, b[i]!, tol, `${what}[${i}]`);
}

describe('the path model (recompute pipeline)', () => {
  it('an empty document has no samples, no markers and length 0', () => {
    const model = createPathModel(math, MODEL_PARTS);
    model.update(EMPTY_DOCUMENT);
    expect(model.samples.length).toBe(0);
    expect(model.markers.length).toBe(0);
    expect(model.arc.length).toBe(0);
  });

  it('one point: no segment, nothing drawn but the point', () => {
    const model = createPathModel(math, MODEL_PARTS);
    model.update(docOf([{ x: 1, y: 2 }]));
    expect(model.spline.segmentCount).toBe(0);
    expect(model.samples.length).toBe(0);
  });

  it('density 0 gives no markers, with arc length on or off', () => {
    for (const arcLength of [true, false]) {
      const model = createPathModel(math, MODEL_PARTS);
      model.update(
        docOf(
          [
            { x: 0, y: 0 },
            { x: 100, y: 0 },
            { x: 200, y: 50 },
          ],
          { density: 0, arcLength },
        ),
      );
      expect(model.markers.length).toBe(0);
    }
  });

  it('samples grain per segment; density × segments markers, plus the end of an open path with arc length on', () => {
    const model = createPathModel(math, MODEL_PARTS);
    const doc = docOf(
      [
        { x: 0, y: 0 },
        { x: 100, y: 0 },
        { x: 200, y: 50 },
      ],
      { grain: 8, density: 3 },
    );
    model.update(doc);
    expect(model.samples.length).toBe(2 * (2 * 8 + 1));
    expect(model.markers.length).toBe(2 * (2 * 3 + 1));
    expect(model.markersAlongPath).toBe(true);
    expect(model.lastUpdate).toBe('full');
    model.update(setSettings(doc, { arcLength: false }).doc);
    expect(model.markers.length).toBe(2 * 2 * 3);
    expect(model.markersAlongPath).toBe(false);
  });

  it('the default arc-length method is gauss', () => {
    expect(EMPTY_DOCUMENT.settings.arcMethod).toBe('gauss');
  });

  // One long and one short segment: 10 px then 90 px along a straight line (τ = 0, no overshoot).
  const LONG_SHORT = [
    { x: 0, y: 0 },
    { x: 10, y: 0 },
    { x: 100, y: 0 },
  ];

  it('arc length on: markers at equal spacing along the whole curve, a long segment and a short one alike', () => {
    const model = createPathModel(math, MODEL_PARTS);
    model.update(docOf(LONG_SHORT, { density: 4, arcLength: true, tension: 0 }));
    const m = model.markers;
    // M = 4 · 2 = 8 steps of 100/8 = 12.5 px, both ends included.
    expect(m.length).toBe(2 * 9);
    for (let k = 0; k <= 8; k++) {
      expectClose(m[2 * k]!, 12.5 * k, 1e-6, `marker ${k} x`);
      expectClose(m[2 * k + 1]!, 0, 1e-9, `marker ${k} y`);
    }
  });

  it('arc length on: the arc distances of the markers on a curved path are k·L/M (via distanceAt)', () => {
    const model = createPathModel(math, MODEL_PARTS);
    const points = [
      { x: 0, y: 0 },
      { x: 30, y: 40 },
      { x: 300, y: -60 },
      { x: 320, y: 10 },
    ];
    model.update(docOf(points, { density: 5, arcLength: true }));
    const { arc, spline } = model;
    const M = 5 * spline.segmentCount;
    expect(model.markers.length).toBe(2 * (M + 1));
    for (let k = 0; k <= M; k++) {
      // The marker's own (segment, u), found by arc length, must be the one whose distance is k·L/M …
      const at = arc.at((k * arc.length) / M);
      expectClose(arc.distanceAt(at.segment, at.u), (k * arc.length) / M, 1e-6, `distance of marker ${k}`);
      // … and the marker sits at that point of the curve.
      const p = spline.point(at.segment, at.u);
      expectClose(model.markers[2 * k]!, p.x, 1e-6, `marker ${k} x`);
      expectClose(model.markers[2 * k + 1]!, p.y, 1e-6, `marker ${k} y`);
    }
    // The long segment holds more markers than the short ones, at the same spacing.
    const inSegment = new Array<number>(spline.segmentCount).fill(0);
    for (let k = 0; k < M; k++) inSegment[arc.at((k * arc.length) / M).segment]!++;
    expect(Math.max(...inSegment)).toBeGreaterThan(Math.min(...inSegment) + 2);
  });

  it('arc length on, closed path: M markers, the closing point not doubled', () => {
    const model = createPathModel(math, MODEL_PARTS);
    const square = [
      { x: 0, y: 0 },
      { x: 100, y: 0 },
      { x: 100, y: 100 },
      { x: 0, y: 100 },
    ];
    model.update(docOf(square, { density: 3, arcLength: true, closed: true }));
    const M = 3 * 4;
    expect(model.markers.length).toBe(2 * M);
    const m = model.markers;
    const first = { x: m[0]!, y: m[1]! };
    const last = { x: m[2 * M - 2]!, y: m[2 * M - 1]! };
    // The gap from the last marker back round to the first is a whole spacing (a doubled closing point: 0).
    expect(Math.hypot(first.x - last.x, first.y - last.y)).toBeGreaterThan(0.5 * (model.arc.length / M));
    for (let k = 0; k < M; k++) {
      const at = model.arc.at((k * model.arc.length) / M);
      expectClose(m[2 * k]!, at.x, 1e-9, `marker ${k} x`);
      expectClose(m[2 * k + 1]!, at.y, 1e-9, `marker ${k} y`);
    }
  });

  it('arc length off: markers sit at equal steps of u in each segment, bunching on the short one', () => {
    const model = createPathModel(math, MODEL_PARTS);
    const doc = docOf(LONG_SHORT, { density: 4, arcLength: false, tension: 0 });
    model.update(doc);
    expect(model.markers.length).toBe(2 * 8);
    for (let seg = 0; seg < 2; seg++) {
      for (let j = 0; j < 4; j++) {
        const p = model.spline.point(seg, j / 4);
        expectClose(model.markers[2 * (4 * seg + j)]!, p.x, 1e-12, 'x');
        expectClose(model.markers[2 * (4 * seg + j) + 1]!, p.y, 1e-12, 'y');
      }
    }
    // Arc distances between neighbours: under 10 px on the short segment, over 10 px on the long one.
    const d = (k: number): number => model.arc.distanceAt(Math.floor(k / 4), (k % 4) / 4);
    expect(d(1) - d(0)).toBeLessThan(10);
    expect(d(6) - d(5)).toBeGreaterThan(20);
  });

  it('a moved point recomputes only the affected segments, with the same result as a full recompute', () => {
    const kinds: readonly Settings['kind'][] = SPLINE_KINDS;
    const coord = fc.double({ min: -500, max: 500, noNaN: true });
    const pt = fc.record({ x: coord, y: coord });
    fc.assert(
      fc.property(
        fc.array(pt, { minLength: 4, maxLength: 40 }),
        fc.constantFrom(...kinds),
        fc.boolean(),
        fc.nat(),
        pt,
        fc.boolean(),
        (points, kind, closed, k, to, arcLength) => {
          const doc = docOf(points, { kind, closed, grain: 5, density: 2, arcLength });
          const index = k % points.length;
          const moved = movePoint(doc, index, to);
          const inc = createPathModel(math, MODEL_PARTS);
          inc.update(doc);
          inc.update(moved.doc, moved.change);
          if (moved.doc !== doc) expect(inc.lastUpdate).toBe('partial');
          const ref = createPathModel(math, MODEL_PARTS);
          ref.update(moved.doc);
          expectArraysClose(inc.samples, ref.samples, 1e-9, 'samples');
          expectClose(inc.arc.length, ref.arc.length, 1e-9, 'length');
          expectArraysClose(inc.markers, ref.markers, 1e-6, 'markers');
          expect(inc.markersAlongPath).toBe(arcLength);
        },
      ),
      { seed: 4711, numRuns: 150 },
    );
  });

  it('before its parts, a moved point is a full recompute with the same geometry; after useParts, partial', () => {
    const points = Array.from({ length: 30 }, (_, i) => ({ x: 40 * i, y: 100 * Math.sin(i) }));
    const doc = docOf(points, { grain: 7, density: 3 });
    const moved = movePoint(doc, 12, { x: 470, y: -80 });
    const early = createPathModel(math);
    early.update(doc);
    expect(early.hasParts).toBe(false);
    expect(early.affected(12)).toEqual({ first: 0, last: -1 });
    early.update(moved.doc, moved.change);
    expect(early.lastUpdate).toBe('full');
    const ref = createPathModel(math, MODEL_PARTS);
    ref.update(doc);
    ref.update(moved.doc, moved.change);
    expect(ref.lastUpdate).toBe('partial');
    expectArraysClose(early.samples, ref.samples, 1e-9, 'samples');
    expectClose(early.arc.length, ref.arc.length, 1e-9, 'length');
    expectArraysClose(early.markers, ref.markers, 1e-6, 'markers');

    early.useParts(MODEL_PARTS);
    expect(early.hasParts).toBe(true);
    expect(early.affected(12)).toEqual(ref.affected(12));
    const back = movePoint(moved.doc, 12, points[12]!);
    early.update(back.doc, back.change);
    expect(early.lastUpdate).toBe('partial');
  });

  it('before its parts, the model has only the kinds and methods of its own math; after useParts, every one', () => {
    const first = createPathModel(FIRST_STAGE_MATH);
    const doc = docOf(LONG_SHORT, { kind: 'b-spline' });
    first.update(doc);
    const simpson = setSettings(doc, { arcMethod: 'simpson' });
    expect(() => {
      first.update(simpson.doc, simpson.change);
    }).toThrow(new RangeError("The 'simpson' arc-length method is not loaded."));
    const natural = setSettings(doc, { kind: 'natural' });
    expect(() => {
      first.update(natural.doc, natural.change);
    }).toThrow(new RangeError("The 'natural' curve is not loaded."));
    expect(first.doc).toBe(doc);
    first.useParts(MODEL_PARTS);
    first.update(simpson.doc, simpson.change);
    expect(first.arc.method).toBe('simpson');
    const both = setSettings(simpson.doc, { kind: 'natural' });
    first.update(both.doc, both.change);
    const ref = createPathModel(math, MODEL_PARTS);
    ref.update(both.doc);
    expectArraysClose(first.samples, ref.samples, 0, 'samples');
  });

  it('without math, it holds the points only; useParts derives them, as a model made with the parts', () => {
    const doc = docOf(LONG_SHORT, { kind: 'natural', density: 3 });
    const empty = createPathModel(null);
    expect(empty.useParts(MODEL_PARTS)).toBe(false); // no document yet: nothing to derive
    expect(empty.derived).toBe(true); // but it has its math now, as a model made with the parts
    const bare = createPathModel(null);
    expect(bare.derived).toBe(false);
    bare.update(doc);
    expect(bare.doc).toBe(doc);
    expect(bare.derived).toBe(false);
    expect(bare.spline.segmentCount).toBe(0);
    expect(bare.samples.length).toBe(0);
    expect(bare.markers.length).toBe(0);
    expect(bare.arc.length).toBe(0);
    expect(bare.arc.method).toBe(doc.settings.arcMethod);
    expect(() => bare.arc.at(0)).toThrow(new RangeError(NO_SEGMENTS));
    // Markers alone changed, or a point moved: still none, and nothing refused.
    const denser = setSettings(doc, { density: 5 });
    bare.update(denser.doc, denser.change);
    const moved = movePoint(denser.doc, 1, { x: 5, y: 5 });
    bare.update(moved.doc, moved.change);
    expect(bare.markers.length).toBe(0);
    expect(bare.lastUpdate).toBe('full');
    const version = bare.version;

    expect(bare.useParts(MODEL_PARTS)).toBe(true);
    expect(bare.derived).toBe(true);
    expect(bare.version).toBe(version + 1);
    const ref = createPathModel(null, MODEL_PARTS);
    ref.update(moved.doc);
    expect(ref.derived).toBe(true);
    expect(bare.spline.segmentCount).toBe(ref.spline.segmentCount);
    expectArraysClose(bare.samples, ref.samples, 0, 'samples');
    expectArraysClose(bare.markers, ref.markers, 0, 'markers');
    expect(bare.arc.length).toBe(ref.arc.length);
    // Derived already: installing again derives nothing.
    expect(bare.useParts(MODEL_PARTS)).toBe(false);
    expect(bare.version).toBe(version + 1);
  });

  it('the first-stage math derives as the full math for its kinds and method', () => {
    const doc = docOf(LONG_SHORT, { kind: 'b-spline', density: 3 });
    const first = createPathModel(FIRST_STAGE_MATH);
    expect(first.derived).toBe(true);
    first.update(doc);
    const ref = createPathModel(math);
    ref.update(doc);
    expectArraysClose(first.samples, ref.samples, 0, 'samples');
    expectArraysClose(first.markers, ref.markers, 0, 'markers');
    expect(first.arc.length).toBe(ref.arc.length);
  });

  it('before its parts, a large path is recomputed in one task, not in steps', () => {
    const points = Array.from({ length: 20_002 }, (_, i) => ({ x: i, y: i % 2 }));
    const doc = docOf(points, { grain: 2, density: 1 });
    expect(createPathModel(math).updateSteps(doc)).toBeNull();
    expect(createPathModel(math, MODEL_PARTS).updateSteps(doc)).not.toBeNull();
  });

  it('a rejected document leaves the model as it was', () => {
    const model = createPathModel(math, MODEL_PARTS);
    const good = docOf([
      { x: 0, y: 0 },
      { x: 50, y: 50 },
    ]);
    model.update(good);
    const version = model.version;
    const bad = docOf([
      { x: 0, y: 0 },
      { x: Number.NaN, y: 50 },
    ]);
    expect(() => {
      model.update(bad);
    }).toThrow(RangeError);
    expect(model.doc).toBe(good);
    expect(model.version).toBe(version);
    expect(model.samples.length).toBe(2 * (16 + 1));
  });

  it('a setting that does not shape the curve keeps the geometry', () => {
    const model = createPathModel(math, MODEL_PARTS);
    const doc = docOf([
      { x: 0, y: 0 },
      { x: 50, y: 50 },
      { x: 90, y: 0 },
    ]);
    model.update(doc);
    const samples = model.samples;
    const faster = setSettings(doc, { speed: 400 });
    model.update(faster.doc, faster.change);
    expect(model.samples).toBe(samples);
    expect(model.lastUpdate).toBe('none');
  });

  it('the version grows with what is recomputed, not with a setting that derives nothing', () => {
    const model = createPathModel(math, MODEL_PARTS);
    const doc = docOf([
      { x: 0, y: 0 },
      { x: 50, y: 50 },
      { x: 90, y: 0 },
    ]);
    model.update(doc);
    const version = model.version;
    const plain = setSettings(doc, { showPolygon: false, speed: 400 });
    model.update(plain.doc, plain.change);
    expect(model.doc).toBe(plain.doc);
    expect(model.version).toBe(version);
    // The markers are recomputed for a new density: a new version.
    const denser = setSettings(plain.doc, { density: plain.doc.settings.density + 1 });
    model.update(denser.doc, denser.change);
    expect(model.version).toBe(version + 1);
    const moved = setSettings(denser.doc, { tension: 0.2 });
    model.update(moved.doc, moved.change);
    expect(model.version).toBe(version + 2);
  });
});

describe('the path model buffers', () => {
  it('samples and markers of a recompute of the same size land in the buffers already there', () => {
    const model = createPathModel(math, MODEL_PARTS);
    const points = [
      { x: 0, y: 0 },
      { x: 100, y: 50 },
      { x: 200, y: -20 },
      { x: 300, y: 40 },
    ];
    model.update(docOf(points, { grain: 32 }));
    const samples = model.samples.buffer;
    const markers = model.markers.buffer;
    model.update(docOf(points, { grain: 32, tension: 0.2 }));
    expect(model.lastUpdate).toBe('full');
    expect(model.samples.buffer).toBe(samples);
    expect(model.markers.buffer).toBe(markers);
    // And they hold the new curve, not the old one: equal to a fresh model's.
    const fresh = createPathModel(math, MODEL_PARTS);
    fresh.update(docOf(points, { grain: 32, tension: 0.2 }));
    expectArraysClose(model.samples, fresh.samples, 0, 'samples');
    expectArraysClose(model.markers, fresh.markers, 0, 'markers');
  });
});
