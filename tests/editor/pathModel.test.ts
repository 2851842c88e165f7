import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { movePoint, setSettings } from '../../src/document/edits';
import { EMPTY_DOCUMENT, type PathDocument, type Settings } from '../../src/document/types';
import { createPathModel } from '../../src/editor/pathModel';
import { parameterize, reparameterize } from '../../src/spline';
import { expectClose } from '../helpers/close';

const arcs = { parameterize, reparameterize };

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
    const model = createPathModel(arcs);
    model.update(EMPTY_DOCUMENT);
    expect(model.samples.length).toBe(0);
    expect(model.markers.length).toBe(0);
    expect(model.arc.length).toBe(0);
  });

  it('one point: no segment, nothing drawn but the point', () => {
    const model = createPathModel(arcs);
    model.update(docOf([{ x: 1, y: 2 }]));
    expect(model.spline.segmentCount).toBe(0);
    expect(model.samples.length).toBe(0);
  });

  it('samples grain per segment and density markers per segment', () => {
    const model = createPathModel(arcs);
    model.update(docOf([{ x: 0, y: 0 }, { x: 100, y: 0 }, { x: 200, y: 50 }], { grain: 8, density: 3 }));
    expect(model.samples.length).toBe(2 * (2 * 8 + 1));
    expect(model.markers.length).toBe(2 * 2 * 3);
    expect(model.lastUpdate).toBe('full');
  });

  it('markers with arc length on are equally spaced along each segment of a straight line', () => {
    const model = createPathModel(arcs);
    // Uneven point spacing and τ = 0 (no overshoot): equal steps of u would bunch, equal arc length does not.
    model.update(docOf([{ x: 0, y: 0 }, { x: 10, y: 0 }, { x: 100, y: 0 }], { density: 4, arcLength: true, tension: 0 }));
    const m = model.markers;
    const expected = [0, 2.5, 5, 7.5, 10, 32.5, 55, 77.5];
    expected.forEach((x, k) => {
      expectClose(m[2 * k]!, x, 1e-6, `marker ${k}`);
      expectClose(m[2 * k + 1]!, 0, 1e-9, `marker ${k} y`);
    });
  });

  it('markers with arc length off sit at equal steps of u', () => {
    const model = createPathModel(arcs);
    const doc = docOf([{ x: 0, y: 0 }, { x: 10, y: 0 }, { x: 100, y: 0 }], { density: 4, arcLength: false });
    model.update(doc);
    for (let seg = 0; seg < 2; seg++) {
      for (let j = 0; j < 4; j++) {
        const p = model.spline.point(seg, j / 4);
        expectClose(model.markers[2 * (4 * seg + j)]!, p.x, 1e-12, 'x');
        expectClose(model.markers[2 * (4 * seg + j) + 1]!, p.y, 1e-12, 'y');
      }
    }
  });

  it('a moved point recomputes only the affected segments, with the same result as a full recompute', () => {
    const kinds: Settings['kind'][] = ['cardinal', 'blended-parabola', 'b-spline', 'bezier'];
    const coord = fc.double({ min: -500, max: 500, noNaN: true });
    const pt = fc.record({ x: coord, y: coord });
    fc.assert(
      fc.property(
        fc.array(pt, { minLength: 4, maxLength: 40 }),
        fc.constantFrom(...kinds),
        fc.boolean(),
        fc.nat(),
        pt,
        (points, kind, closed, k, to) => {
          const doc = docOf(points, { kind, closed, grain: 5, density: 2 });
          const index = k % points.length;
          const moved = movePoint(doc, index, to);
          const inc = createPathModel(arcs);
          inc.update(doc);
          inc.update(moved.doc, moved.change);
          if (moved.doc !== doc) expect(inc.lastUpdate).toBe('partial');
          const ref = createPathModel(arcs);
          ref.update(moved.doc);
          expectArraysClose(inc.samples, ref.samples, 1e-9, 'samples');
          expectClose(inc.arc.length, ref.arc.length, 1e-9, 'length');
          expectArraysClose(inc.markers, ref.markers, 1e-6, 'markers');
        },
      ),
      { seed: 4711, numRuns: 150 },
    );
  });

  it('a rejected document leaves the model as it was', () => {
    const model = createPathModel(arcs);
    const good = docOf([{ x: 0, y: 0 }, { x: 50, y: 50 }]);
    model.update(good);
    const version = model.version;
    const bad = docOf([{ x: 0, y: 0 }, { x: Number.NaN, y: 50 }]);
    expect(() => model.update(bad)).toThrow(RangeError);
    expect(model.doc).toBe(good);
    expect(model.version).toBe(version);
    expect(model.samples.length).toBe(2 * (16 + 1));
  });

  it('a setting that does not shape the curve keeps the geometry', () => {
    const model = createPathModel(arcs);
    const doc = docOf([{ x: 0, y: 0 }, { x: 50, y: 50 }, { x: 90, y: 0 }]);
    model.update(doc);
    const samples = model.samples;
    const faster = setSettings(doc, { speed: 400 });
    model.update(faster.doc, faster.change);
    expect(model.samples).toBe(samples);
    expect(model.lastUpdate).toBe('none');
  });
});
