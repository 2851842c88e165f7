/** A pre-drawn round dot: stamping it with drawImage is much cheaper than filling thousands of arcs. */
export interface DotStamp {
  readonly canvas: OffscreenCanvas;
  /** Its side, CSS px (the dot's diameter plus its stroke and about a pixel of anti-aliasing), a whole number of device px. */
  readonly size: number;
}

const cache = new Map<string, DotStamp>();

/**
 * A dot of `radius` CSS px filled with `fill` and, when `stroke` is given, outlined `strokeWidth` CSS px
 * wide, rasterised at `dpr` device px per CSS px. Cached by its parameters.
 */
export function dotStamp(
  radius: number,
  fill: string,
  stroke: string | null,
  strokeWidth: number,
  dpr: number,
): DotStamp {
  const key = `${radius}|${fill}|${stroke}|${strokeWidth}|${dpr}`;
  const hit = cache.get(key);
  if (hit) return hit;
  // An even number of device px, so a dot centred on a whole pixel coordinate lands on the pixel grid
  // unresampled (crisp) at zoom 1.
  const side = 2 * Math.ceil((radius + strokeWidth + 1) * dpr);
  const size = side / dpr;
  const canvas = new OffscreenCanvas(side, side);
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('Pathlab: this browser gives no offscreen 2D canvas context');
  ctx.scale(dpr, dpr);
  ctx.beginPath();
  ctx.arc(size / 2, size / 2, radius, 0, 2 * Math.PI);
  ctx.fillStyle = fill;
  ctx.fill();
  if (stroke) {
    ctx.strokeStyle = stroke;
    ctx.lineWidth = strokeWidth;
    ctx.stroke();
  }
  const stamp = { canvas, size };
  cache.set(key, stamp);
  return stamp;
}
