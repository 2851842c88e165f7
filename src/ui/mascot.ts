// The header's mascot: a tiny car on a wavy road. It rests on an idle page and drives while hovered and
// while the car on the canvas plays (the header sets `is-driving`). The motion is CSS (offset-path along the
// same path the road draws) and never runs under prefers-reduced-motion: reduce (see panel.css).
import { SVG_NS } from './icons';

/** The road, in the mascot box's px (140 × 36); panel.css moves the car along the same path. */
export const MASCOT_ROAD = 'M2 26C22 26 30 8 50 8S78 28 98 28S122 12 138 12';

function svgEl<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number>,
): SVGElementTagNameMap[K] {
  const el = document.createElementNS(SVG_NS, tag);
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
  return el;
}

function wheel(cx: number): SVGGElement {
  const g = svgEl('g', { class: 'pl-mascot-wheel' });
  g.append(
    svgEl('circle', { cx, cy: 10, r: 2.4 }),
    svgEl('path', { d: `M${cx - 2.4} 10h4.8M${cx} 7.6v4.8`, class: 'pl-mascot-spoke' }),
  );
  return g;
}

/** Builds the decorative mascot (aria-hidden): a road and a car that drives along it. */
export function createMascot(): HTMLElement {
  const box = document.createElement('div');
  box.className = 'pl-mascot';
  box.setAttribute('aria-hidden', 'true');

  const road = svgEl('svg', { class: 'pl-mascot-road', viewBox: '0 0 140 36', width: 140, height: 36 });
  road.append(svgEl('path', { d: MASCOT_ROAD }));

  const car = document.createElement('div');
  car.className = 'pl-mascot-car';
  const body = svgEl('svg', { viewBox: '0 0 22 13', width: 22, height: 13 });
  body.append(
    svgEl('path', { class: 'pl-mascot-cabin', d: 'M5.5 5 8.5 1.5h5.5L17 5z' }),
    svgEl('rect', { class: 'pl-mascot-body', x: 1, y: 4.5, width: 20, height: 5, rx: 2 }),
    wheel(6),
    wheel(16),
  );
  car.append(body);
  box.append(road, car);
  return box;
}
