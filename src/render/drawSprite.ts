// The sprite the document asks for (car or walker), drawn at its pose at a constant size on screen. Each
// sprite's drawing is a chunk of its own, loaded by loadSprite when a document first asks for it (an empty
// page draws no sprite, so none is in the initial JavaScript).
import type { SpriteAnchor, SpriteKind } from '../document';
import type { Ctx2D } from './context';
import type { SpritePose } from '../motion';

/** Car length, nose to tail, CSS px. */
export const CAR_SIZE = 56;
/** Walker height, head to sole, CSS px. */
export const WALKER_SIZE = 46;

/** Draws one sprite at `pose` on a context carrying the world transform; `size` in the same px as the pose. */
export type DrawSprite = (ctx: Ctx2D, pose: Readonly<SpritePose>, style: SpriteStyle) => void;

/** How big to draw a sprite and where it stands: on the path point or centred on it. */
export interface SpriteStyle {
  size: number;
  anchor: SpriteAnchor;
}

/** Each sprite kind's drawing (null until loadSprite has loaded it) and its size on screen, CSS px. */
const SPRITES: Record<SpriteKind, { draw: DrawSprite | null; size: number }> = {
  car: { draw: null, size: CAR_SIZE },
  walker: { draw: null, size: WALKER_SIZE },
};

/** The sprites' chunks, each imported once. */
const LOADERS: Readonly<Record<SpriteKind, () => Promise<DrawSprite>>> = {
  car: async () => (await import('./car')).drawCar,
  walker: async () => (await import('./walker')).drawWalker,
};
const loading = new Map<SpriteKind, Promise<void>>();

/** Whether the `kind` sprite's drawing is loaded, so drawSprite draws it. */
export function spriteReady(kind: SpriteKind): boolean {
  return SPRITES[kind].draw !== null;
}

/**
 * Loads the `kind` sprite's drawing (its chunk); resolves at once for a loaded kind. A failed
 * import rejects, and the next call tries again.
 */
export function loadSprite(kind: SpriteKind): Promise<void> {
  if (spriteReady(kind)) return Promise.resolve();
  let pending = loading.get(kind);
  if (!pending) {
    pending = LOADERS[kind]().then(
      (draw) => {
        SPRITES[kind].draw = draw;
      },
      (error: unknown) => {
        loading.delete(kind);
        throw error;
      },
    );
    loading.set(kind, pending);
  }
  return pending;
}

/** The style handed to the sprite's drawing: one record, rewritten each frame. */
const style: SpriteStyle = { size: 0, anchor: 'path' };

/**
 * Draws the `kind` sprite at `pose` (world px) on a context carrying the world transform of a view zoomed by
 * `scale` (screen px per world px, > 0), standing on the pose point or centred on it (`anchor`). The size is
 * divided by the zoom, so the sprite keeps its CSS px size on screen whatever the zoom. Leaves the context's
 * state as it found it. Draws nothing while the kind's drawing is not loaded yet (see loadSprite).
 */
export function drawSprite(
  ctx: Ctx2D,
  kind: SpriteKind,
  pose: Readonly<SpritePose>,
  scale: number,
  anchor: SpriteAnchor = 'path',
): void {
  const sprite = SPRITES[kind];
  const draw = sprite.draw;
  if (draw === null) return;
  style.size = sprite.size / scale;
  style.anchor = anchor;
  ctx.save();
  draw(ctx, pose, style);
  ctx.restore();
}
