import { describe, expect, it } from 'vitest';
import { round3 } from './round.ts';

describe('round3', () => {
  it('keeps three decimals, as the fields show them', () => {
    expect(round3(1.23456)).toBe(1.235);
    expect(round3(-7.0004)).toBe(-7);
    expect(round3(12)).toBe(12);
  });
});
