// A seeded monkey: 1,000 random user actions (clicks, drags, keys, control changes, undo, redo, ...) and
// then the autosaved document must be valid, equal to the one on screen, and come back after a reload.
import { afterAll, describe, it } from 'vitest';
import { closeBrowser } from './harness';
import { runMonkey } from './monkey';

afterAll(closeBrowser);

const SEED = 0x5eed_0006;
const ACTIONS = 1000;

describe('monkey test', () => {
  it(`${ACTIONS} seeded random actions end with no page error and a valid saved document that reloads`, async () => {
    await runMonkey(ACTIONS, SEED, 'persistence-monkey');
  }, 600_000);
});
