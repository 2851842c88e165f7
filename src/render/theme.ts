/** Colours and sizes of the canvas drawing; sizes in CSS px, whatever the zoom. */
export const THEME = {
  background: '#ffffff',
  grid: 'rgba(29, 36, 51, 0.06)',
  gridMajor: 'rgba(29, 36, 51, 0.11)',
  polygon: '#8a93a6',
  polygonWidth: 1,
  curve: '#0f8b7f',
  curveWidth: 2.5,
  marker: '#e0601f',
  markerRadius: 2.6,
  point: '#ffffff',
  pointStroke: '#1d2433',
  pointRadius: 5,
  selected: '#2563eb',
  selectedRadius: 8,
  hint: '#6b7385',
} as const;
