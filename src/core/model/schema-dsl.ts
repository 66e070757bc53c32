// A tiny declarative schema language. One description of the scene file (schema.ts) drives the
// validator (validate.ts), the writer (write.ts) and the JSON Schema (json-schema.ts), so the three
// cannot drift apart. Only the kinds the format needs exist; add one when the format needs it.

export type Vec3Default = readonly [number, number, number];

interface FieldBase {
  /** One sentence for people: ends up in the JSON Schema and in docs. */
  readonly description: string;
  /** Missing is an error. Fields with a default (or `defaultFrom`) are not required. */
  readonly required: boolean;
}

export interface LiteralField extends FieldBase {
  readonly kind: 'literal';
  readonly value: string;
}

export interface IntegerField extends FieldBase {
  readonly kind: 'integer';
  readonly min: number;
  readonly max: number;
}

export interface NumberField extends FieldBase {
  readonly kind: 'number';
  readonly min: number;
  readonly max: number;
  /** The range is (min, max] instead of [min, max] (a scale of 0 would make the object vanish). */
  readonly exclusiveMin?: boolean;
  readonly default?: number;
}

export interface StringField extends FieldBase {
  readonly kind: 'string';
  readonly minLength: number;
  readonly maxLength?: number;
  /**
   * When missing, take the value of this sibling field (the object's name defaults to its id),
   * which must come before it in the record. The value taken obeys this field's maxLength too.
   */
  readonly defaultFrom?: string;
  /** The whole text must match (an asset's SHA-256 in hex); `patternName` says what it is in messages. */
  readonly pattern?: RegExp;
  readonly patternName?: string;
}

export interface EnumField extends FieldBase {
  readonly kind: 'enum';
  readonly values: readonly string[];
  readonly default?: string;
  /** Messages list the values without quotes (`one of +x, -x, …`): for values that are symbols, not words. */
  readonly plainValues?: boolean;
}

/** Three finite numbers, each within ±limit. */
export interface Vec3Field extends FieldBase {
  readonly kind: 'vec3';
  readonly default?: Vec3Default;
  readonly limit: number;
}

/** An sRGB colour as `#rrggbb` (either case). */
export interface ColorField extends FieldBase {
  readonly kind: 'color';
  readonly default?: string;
}

export interface BooleanField extends FieldBase {
  readonly kind: 'boolean';
  readonly default?: boolean;
}

/** Version 2: an object id (a non-empty string) or a point, three finite numbers within ±limit. */
export interface IdOrPointField extends FieldBase {
  readonly kind: 'id-or-point';
  readonly limit: number;
}

/**
 * Bytes, written in the file as standard base64 text (RFC 4648 §4, with padding) and held in the
 * document as a Uint8Array (an asset's GLB: the autosave stores it by structured clone, never as text).
 */
export interface BytesField extends FieldBase {
  readonly kind: 'bytes';
  readonly maxBytes: number;
  /** A sibling string field, before this one, that must hold the SHA-256 of the bytes (hex). */
  readonly hashIn?: string;
}

export type FieldMap = Readonly<Record<string, Field>>;

/** A JSON object with known fields; unknown fields are kept in `extra`. */
export interface RecordField<F extends FieldMap = FieldMap> extends FieldBase {
  readonly kind: 'record';
  /** Name of the definition in the JSON Schema (`$defs`). */
  readonly title: string;
  readonly fields: F;
  /** An optional record that is missing stays missing (read and written as absent) instead of reading as `{}`. */
  readonly absentWhenMissing?: boolean;
}

export interface ListField extends FieldBase {
  readonly kind: 'list';
  readonly item: RecordField;
  /** Singular noun for messages: "must have at least 1 keyframe". */
  readonly itemNoun: string;
  readonly minItems: number;
  readonly maxItems: number;
  /** A string field of the items whose values must differ between items. */
  readonly uniqueBy?: string;
  /** Version 2 lists (the assets) may be missing: they stay missing, as optional numbers do. */
  readonly optional?: boolean;
}

export type Field =
  | LiteralField
  | IntegerField
  | NumberField
  | StringField
  | EnumField
  | Vec3Field
  | ColorField
  | BooleanField
  | IdOrPointField
  | BytesField
  | RecordField
  | ListField;

export const literal = (value: string, description: string): LiteralField => ({
  kind: 'literal', value, required: true, description,
});

export const integer = (o: { min: number; max: number }, description: string): IntegerField => ({
  kind: 'integer', required: true, ...o, description,
});

/**
 * A number field. `optional` fields have no default: when missing they stay missing (read and
 * written as absent), and whoever uses them supplies the meaning of "not set".
 */
export const number = (
  o: { min?: number; max?: number; exclusiveMin?: boolean; default?: number; optional?: boolean },
  description: string,
): NumberField => ({
  kind: 'number',
  min: o.min ?? -Number.MAX_VALUE,
  max: o.max ?? Number.MAX_VALUE,
  ...(o.exclusiveMin === true ? { exclusiveMin: true } : {}),
  ...(o.default === undefined ? {} : { default: o.default }),
  required: o.default === undefined && o.optional !== true,
  description,
});

/** `#rrggbb`; `optional` as for number. */
export const color = (o: { default?: string; optional?: boolean }, description: string): ColorField => ({
  kind: 'color',
  ...(o.default === undefined ? {} : { default: o.default }),
  required: o.default === undefined && o.optional !== true,
  description,
});

/** true or false; `optional` as for number. */
export const flag = (o: { default?: boolean; optional?: boolean }, description: string): BooleanField => ({
  kind: 'boolean',
  ...(o.default === undefined ? {} : { default: o.default }),
  required: o.default === undefined && o.optional !== true,
  description,
});

/** An object id or a point `[x, y, z]`; `optional` as for number. */
export const idOrPoint = (o: { limit: number; optional?: boolean }, description: string): IdOrPointField => ({
  kind: 'id-or-point', limit: o.limit, required: o.optional !== true, description,
});

export const text = (
  o: { minLength?: number; maxLength?: number; defaultFrom?: string; optional?: boolean; pattern?: RegExp; patternName?: string },
  description: string,
): StringField => {
  const { optional, ...rest } = o;
  return { kind: 'string', ...rest, minLength: o.minLength ?? 0, required: o.defaultFrom === undefined && optional !== true, description };
};

/** Base64 bytes of at most `maxBytes` once decoded. */
export const bytes = (o: { maxBytes: number; hashIn?: string }, description: string): BytesField => ({
  kind: 'bytes', ...o, required: true, description,
});

/** One of `values`; `optional` as for number. */
export const oneOf = (
  values: readonly string[],
  o: { default?: string; optional?: boolean; plainValues?: boolean },
  description: string,
): EnumField => ({
  kind: 'enum', values,
  ...(o.default === undefined ? {} : { default: o.default }),
  ...(o.plainValues === true ? { plainValues: true } : {}),
  required: o.default === undefined && o.optional !== true, description,
});

export const vec3 = (o: { default?: Vec3Default; limit: number; optional?: boolean }, description: string): Vec3Field => ({
  kind: 'vec3',
  ...(o.default === undefined ? {} : { default: o.default }),
  limit: o.limit,
  required: o.default === undefined && o.optional !== true,
  description,
});

/**
 * A record; `optional` records that are missing are read as `{}`, so every field takes its default,
 * unless `absentWhenMissing` (version 2's `orientation`): then a missing record stays out of the file.
 */
export const record = <F extends FieldMap>(
  title: string,
  fields: F,
  o: { optional?: boolean; absentWhenMissing?: boolean },
  description: string,
): RecordField<F> => ({
  kind: 'record', title, fields, required: o.optional !== true,
  ...(o.absentWhenMissing === true ? { absentWhenMissing: true } : {}), description,
});

export const list = (
  item: RecordField,
  o: { itemNoun: string; minItems: number; maxItems: number; uniqueBy?: string; optional?: boolean },
  description: string,
): ListField => ({ kind: 'list', item, ...o, required: o.optional !== true, description });
