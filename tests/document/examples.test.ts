import { describe, expect, it } from 'vitest';
import { EXAMPLES } from '../../src/document/examples';
import { parseDocument, serialize } from '../../src/document/schema';
import { DEFAULT_SETTINGS } from '../../src/document/types';
import { createPathModel } from '../../src/path/pathModel';
import { MODEL_PARTS } from '../../src/path/modelParts';

const byId = (id: string) => {
  const e = EXAMPLES.find((x) => x.id === id);
  if (!e) throw new Error(`no example ${id}`);
  return e;
};

describe('the example documents', () => {
  it('are at least six, with distinct ids and names and a description each', () => {
    expect(EXAMPLES.length).toBeGreaterThanOrEqual(6);
    expect(new Set(EXAMPLES.map((e) => e.id)).size).toBe(EXAMPLES.length);
    expect(new Set(EXAMPLES.map((e) => e.name)).size).toBe(EXAMPLES.length);
    for (const e of EXAMPLES) expect(e.description.length, e.id).toBeGreaterThan(40);
  });

  it('each survives the schema unchanged (save, load) and gives a drivable path', () => {
    for (const e of EXAMPLES) {
      const back = parseDocument(serialize(e.doc));
      expect(back.ok, e.id).toBe(true);
      if (back.ok) expect(back.doc, e.id).toEqual(e.doc);
      const model = createPathModel(null, MODEL_PARTS);
      model.update(e.doc, { kind: 'all' });
      expect(model.arc.length, e.id).toBeGreaterThan(100);
    }
  });

  it('show what they say: τ 0.5 with the Tension slider named, grain 8, arc length off on uneven points, closed loops, a Bézier with handles', () => {
    const tension = byId('tension');
    expect(tension.doc.settings.tension).toBe(0.5);
    expect(tension.description).toMatch(/Tension slider.*0\.2.*1\.2/);

    const coarse = byId('coarse-grain');
    expect(coarse.doc.settings.grain).toBe(8);

    // Uneven: the longest segment is many times the shortest, and markers follow u.
    const uneven = byId('uneven-spacing');
    const gaps = uneven.doc.points
      .slice(1)
      .map((p, i) => Math.hypot(p.x - uneven.doc.points[i]!.x, p.y - uneven.doc.points[i]!.y));
    expect(Math.max(...gaps) / Math.min(...gaps)).toBeGreaterThan(5);
    expect(uneven.doc.settings.arcLength).toBe(false);
    expect(uneven.doc.settings.showMarkers).toBe(true);

    for (const id of ['race-track', 'figure-eight']) expect(byId(id).doc.settings.closed, id).toBe(true);

    const s = byId('bezier-s');
    expect(s.doc.settings.kind).toBe('bezier');
    expect(s.doc.settings.showPolygon).toBe(true);
    // Anchors and two handles between each: 3k + 1 points.
    expect(s.doc.points.length % 3).toBe(1);
    // Everything else is the default, so an example changes only what it is about.
    expect(Object.keys(DEFAULT_SETTINGS).sort()).toEqual(Object.keys(s.doc.settings).sort());
  });
});
