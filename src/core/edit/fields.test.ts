import { describe, expect, it } from 'vitest';
import { keyframeSchema, LIMITS } from '../model/schema.ts';
import { FIELD_RANGES, parseFieldValue } from './fields.ts';

describe('parseFieldValue', () => {
  it('takes plain numbers in range', () => {
    expect(parseFieldValue(' 12.5 ', FIELD_RANGES.speed)).toEqual({ ok: true, value: 12.5 });
    expect(parseFieldValue('2,5', FIELD_RANGES.hold)).toEqual({ ok: true, value: 2.5 });
    expect(parseFieldValue('-0', FIELD_RANGES.positionX)).toEqual({ ok: true, value: 0 });
  });

  it('refuses what is not a number, out of range, or not finite', () => {
    for (const bad of ['', 'abc', '1e400', 'NaN', 'Infinity', '1..2', '0x10', '-1']) {
      const r = parseFieldValue(bad, FIELD_RANGES.speed);
      expect(r.ok, bad).toBe(false);
    }
    expect(parseFieldValue('1001', FIELD_RANGES.speed)).toMatchObject({ ok: false, message: 'Must be a number from 0 to 1000' });
    expect(parseFieldValue('11', FIELD_RANGES.tangent).ok).toBe(false);
  });
});

describe('FIELD_RANGES', () => {
  it('accept what the file format accepts for speed, tangent, hold and scale', () => {
    const { fields } = keyframeSchema;
    for (const name of ['speed', 'tangent', 'hold', 'scale'] as const) {
      const field = fields[name];
      expect({ min: FIELD_RANGES[name].min, max: FIELD_RANGES[name].max }, name).toEqual({ min: field.min, max: field.max });
    }
  });

  it('keep positions and angles inside the file format limit', () => {
    for (const name of ['positionX', 'positionY', 'positionZ', 'rotationX', 'rotationY', 'rotationZ'] as const) {
      expect(FIELD_RANGES[name].max, name).toBeLessThanOrEqual(LIMITS.maxCoordinate);
      expect(FIELD_RANGES[name].min, name).toBe(-FIELD_RANGES[name].max);
    }
  });
});
