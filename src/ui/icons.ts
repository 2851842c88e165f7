// The panel's icons: one small set drawn for this project on a 24 × 24 grid, 2 px round strokes, built with
// DOM APIs (no markup strings). Decorative: the buttons carry the names.

export const SVG_NS = 'http://www.w3.org/2000/svg';

export type IconName =
  'play' | 'pause' | 'restart' | 'undo' | 'redo' | 'clear' | 'fit' | 'chevron' | 'close' | 'help' | 'lecture';

// Each icon is a list of path data strings.
const PATHS: Record<IconName, readonly string[]> = {
  play: ['M7 4.5v15l12-7.5z'],
  pause: ['M8 5v14', 'M16 5v14'],
  restart: ['M4 12a8 8 0 1 0 2.35-5.65', 'M4 4v4.5h4.5'],
  undo: ['M9 14 4 9l5-5', 'M4 9h10.5a5.5 5.5 0 0 1 0 11H11'],
  redo: ['M15 14l5-5-5-5', 'M20 9H9.5a5.5 5.5 0 0 0 0 11H13'],
  clear: ['M4 7h16', 'M10 11v6', 'M14 11v6', 'M6 7l1 13h10l1-13', 'M9 7V4h6v3'],
  fit: ['M4 9V4h5', 'M15 4h5v5', 'M20 15v5h-5', 'M9 20H4v-5', 'M9 12h6', 'M12 9v6'],
  chevron: ['M6 9l6 6 6-6'],
  close: ['M6 6l12 12', 'M18 6 6 18'],
  lecture: ['M3 5h18v11H3z', 'M12 16v4', 'M8 20h8', 'M7 12l3-3 2 2 4-4'],
  help: ['M12 21a9 9 0 1 0 0-18 9 9 0 0 0 0 18z', 'M9.5 9.5a2.5 2.5 0 1 1 3.5 2.3c-.6.3-1 .9-1 1.6v.6', 'M12 17h.01'],
};

/** An inline SVG icon, `aria-hidden`, sized by CSS (1.25em by default) and drawn in currentColor. */
export function icon(name: IconName): SVGSVGElement {
  const svg = document.createElementNS(SVG_NS, 'svg');
  svg.setAttribute('viewBox', '0 0 24 24');
  svg.setAttribute('class', `pl-icon pl-icon-${name}`);
  svg.setAttribute('aria-hidden', 'true');
  svg.setAttribute('focusable', 'false');
  for (const d of PATHS[name]) {
    const path = document.createElementNS(SVG_NS, 'path');
    path.setAttribute('d', d);
    svg.append(path);
  }
  return svg;
}
