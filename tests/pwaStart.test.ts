import { describe, expect, it } from 'vitest';
import { wantsServiceWorker } from '../src/pwaStart';

const url = (s: string) => new URL(s, 'http://127.0.0.1:4173/');

describe('wantsServiceWorker', () => {
  it('never without service workers in the browser', () => {
    expect(wantsServiceWorker(url('/'), 'production', false)).toBe(false);
    expect(wantsServiceWorker(url('/?sw'), 'test', false)).toBe(false);
  });

  it('always in the product build', () => {
    expect(wantsServiceWorker(url('/'), 'production', true)).toBe(true);
    expect(wantsServiceWorker(url('/#doc=abc'), 'production', true)).toBe(true);
  });

  it('never from the dev server, even when asked', () => {
    expect(wantsServiceWorker(url('/'), 'development', true)).toBe(false);
    expect(wantsServiceWorker(url('/?sw'), 'development', true)).toBe(false);
  });

  it('in the test build only when the URL carries ?sw', () => {
    expect(wantsServiceWorker(url('/'), 'test', true)).toBe(false);
    expect(wantsServiceWorker(url('/#sw'), 'test', true)).toBe(false);
    expect(wantsServiceWorker(url('/?sw'), 'test', true)).toBe(true);
    expect(wantsServiceWorker(url('/?sw=1#doc=abc'), 'test', true)).toBe(true);
  });
});
