// The soak: the seeded monkey with 10,000 actions (ten times npm test's), run by `npm run test:soak` only
// (vitest.soak.config.ts): it takes tens of minutes, too long for every test run.
import { afterAll, describe, it } from 'vitest';
import { closeBrowser } from './harness';
import { runMonkey } from './monkey';

afterAll(closeBrowser);

const SEED = 0x5eed_0016;
const ACTIONS = 10_000;

describe('soak', () => {
  it(
    `${ACTIONS} seeded random actions end with no page error and a valid saved document that reloads`,
    async () => {
      await runMonkey(ACTIONS, SEED, 'persistence-soak');
    },
    4 * 3600_000,
  );
});
