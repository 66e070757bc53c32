// What the keyframe window's number fields accept (SPEC §1 ranges). A refused value is never stored.
export type FieldName =
  | 'positionX' | 'positionY' | 'positionZ' | 'rotationX' | 'rotationY' | 'rotationZ'
  | 'speed' | 'tangent' | 'hold' | 'scale';

export interface FieldRange {
  readonly min: number;
  readonly max: number;
  /** min itself is refused: (min, max] (a key's scale must stay above 0). */
  readonly exclusiveMin?: boolean;
}

/** Positions and angles only need to be finite; the others have the file format's ranges. */
export const FIELD_RANGES: Readonly<Record<FieldName, FieldRange>> = {
  positionX: { min: -1e6, max: 1e6 },
  positionY: { min: -1e6, max: 1e6 },
  positionZ: { min: -1e6, max: 1e6 },
  rotationX: { min: -36000, max: 36000 },
  rotationY: { min: -36000, max: 36000 },
  rotationZ: { min: -36000, max: 36000 },
  speed: { min: 0, max: 1000 },
  tangent: { min: 0, max: 10 },
  hold: { min: 0, max: 3600 },
  scale: { min: 0, max: 1000, exclusiveMin: true },
};

export type ParsedNumber = { readonly ok: true; readonly value: number } | { readonly ok: false; readonly message: string };

/** Parses what the user typed: a plain decimal number (comma accepted as decimal point) in range. */
export function parseFieldValue(text: string, range: FieldRange): ParsedNumber {
  const trimmed = text.trim().replace(',', '.');
  if (trimmed === '') return { ok: false, message: 'Enter a number' };
  if (!/^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(trimmed)) {
    return { ok: false, message: `Not a number: ${text.trim().slice(0, 40)}` };
  }
  const value = Number(trimmed);
  if (range.exclusiveMin === true && !(value > range.min && value <= range.max)) {
    return { ok: false, message: `Must be a number greater than ${range.min} and at most ${range.max}` };
  }
  if (!Number.isFinite(value) || value < range.min || value > range.max) {
    return { ok: false, message: `Must be a number from ${range.min} to ${range.max}` };
  }
  return { ok: true, value: Object.is(value, -0) ? 0 : value };
}
