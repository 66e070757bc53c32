import { describe, expect, it } from 'vitest';
import { listSplice } from './list-splice.ts';

describe('listSplice', () => {
  const a = { id: 'a' }, b = { id: 'b' }, c = { id: 'c' }, d = { id: 'd' }, x = { id: 'x' };
  it('finds one appended record', () => {
    expect(listSplice([a, b], [a, b, x])).toEqual({ head: 2, tail: 0, removed: 0, inserted: 1 });
  });
  it('finds one removed record in the middle', () => {
    expect(listSplice([a, b, c, d], [a, b, d])).toEqual({ head: 2, tail: 1, removed: 1, inserted: 0 });
  });
  it('finds one replaced record', () => {
    expect(listSplice([a, b, c], [a, x, c])).toEqual({ head: 1, tail: 1, removed: 1, inserted: 1 });
  });
  it('never lets head and tail overlap when a record repeats', () => {
    expect(listSplice([a, a], [a, a, a])).toEqual({ head: 2, tail: 0, removed: 0, inserted: 1 });
    expect(listSplice([a, a, a], [a])).toEqual({ head: 1, tail: 0, removed: 2, inserted: 0 });
  });
  it('is a whole replacement for unrelated lists and nothing for equal ones', () => {
    expect(listSplice([a, b], [c, d])).toEqual({ head: 0, tail: 0, removed: 2, inserted: 2 });
    expect(listSplice([a, b], [a, b])).toEqual({ head: 2, tail: 0, removed: 0, inserted: 0 });
  });
});
