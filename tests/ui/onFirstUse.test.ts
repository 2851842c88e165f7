import { describe, expect, it } from 'vitest';
import { loadFailure, onFirstUse } from '../../src/ui/onFirstUse';

describe('onFirstUse', () => {
  it('imports nothing until first called, then shares one import between calls', async () => {
    let loads = 0;
    const module = { name: 'help' };
    const said: string[] = [];
    const load = onFirstUse(
      () => {
        loads++;
        return Promise.resolve(module);
      },
      'The help sheet',
      (text) => said.push(text),
    );
    expect(loads).toBe(0);
    const [a, b] = await Promise.all([load(), load()]);
    expect(a).toBe(module);
    expect(b).toBe(module);
    expect(await load()).toBe(module);
    expect(loads).toBe(1);
    expect(said).toEqual([]);
  });

  it('says what did not load and why, resolves to null, and tries again on the next call', async () => {
    let loads = 0;
    const said: string[] = [];
    const load = onFirstUse(
      () => {
        loads++;
        return loads === 1
          ? Promise.reject(new TypeError('Failed to fetch dynamically imported module'))
          : Promise.resolve(42);
      },
      'The Points table',
      (text) => said.push(text),
    );
    expect(await load()).toBeNull();
    expect(said).toHaveLength(1);
    expect(said[0]).toMatch(/^The Points table could not be loaded \(Failed to fetch dynamically imported module\)/);
    expect(said[0]).toContain('try again');
    expect(await load()).toBe(42);
    expect(loads).toBe(2);
    expect(said).toHaveLength(1);
  });
});

describe('loadFailure', () => {
  it('names the part and the reason, for errors and for anything else thrown', () => {
    expect(loadFailure('The help sheet', new Error('offline'))).toMatch(
      /^The help sheet could not be loaded \(offline\)\./,
    );
    expect(loadFailure('The share link code', 'timeout')).toMatch(
      /^The share link code could not be loaded \(timeout\)\./,
    );
  });
});
