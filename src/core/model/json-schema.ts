// The JSON Schema (draft 2020-12) of the scene file, generated from schema.ts. `npm run schema`
// writes it to docs/scene.schema.json; a test fails when that file is out of date.
import { COLOR_PATTERN } from './check-fields.ts';
import type { Field, RecordField } from './schema-dsl.ts';
import { sceneSchema } from './schema.ts';

type JsonObject = Record<string, unknown>;

export function sceneJsonSchema(): JsonObject {
  const defs: Record<string, JsonObject> = {};
  const root = recordSchema(sceneSchema, defs);
  return {
    $schema: 'https://json-schema.org/draft/2020-12/schema',
    title: 'Inbetween scene',
    ...root,
    $comment: 'Generated from src/core/model/schema.ts by `npm run schema`. Not expressible here and '
      + 'checked by the editor: object ids are unique; two consecutive keys with speed 0 lie at the same '
      + 'position; numbers are finite.',
    $defs: defs,
  };
}

/** The text of docs/scene.schema.json. */
export function sceneJsonSchemaText(): string {
  return `${JSON.stringify(sceneJsonSchema(), null, 2)}\n`;
}

function recordSchema(field: RecordField, defs: Record<string, JsonObject>): JsonObject {
  const properties: JsonObject = {};
  const required: string[] = [];
  for (const [name, f] of Object.entries(field.fields)) {
    properties[name] = fieldSchema(f, defs);
    if (f.required) required.push(name);
  }
  return {
    description: field.description,
    type: 'object',
    required,
    properties,
    additionalProperties: true,
  };
}

function ref(field: RecordField, defs: Record<string, JsonObject>): JsonObject {
  defs[field.title] ??= recordSchema(field, defs);
  return { $ref: `#/$defs/${field.title}` };
}

function fieldSchema(field: Field, defs: Record<string, JsonObject>): JsonObject {
  const d = { description: field.description };
  switch (field.kind) {
    case 'literal': return { ...d, const: field.value };
    case 'integer': return { ...d, type: 'integer', minimum: field.min, maximum: field.max };
    case 'number':
      if (field.min === -Number.MAX_VALUE) return { ...d, type: 'number' };
      return field.exclusiveMin === true
        ? { ...d, type: 'number', exclusiveMinimum: field.min, maximum: field.max, default: field.default }
        : { ...d, type: 'number', minimum: field.min, maximum: field.max, default: field.default };
    case 'color': return { ...d, type: 'string', pattern: COLOR_PATTERN.source, default: field.default };
    case 'boolean': return { ...d, type: 'boolean', default: field.default };
    case 'string':
      return { ...d, type: 'string', minLength: field.minLength, maxLength: field.maxLength, pattern: field.pattern?.source };
    case 'bytes':
      return { ...d, type: 'string', contentEncoding: 'base64', contentMediaType: 'model/gltf-binary' };
    case 'enum': return { ...d, enum: field.values, default: field.default };
    case 'vec3':
      return {
        ...d, type: 'array', items: { type: 'number', minimum: -field.limit, maximum: field.limit },
        minItems: 3, maxItems: 3, default: field.default,
      };
    case 'id-or-point':
      return {
        ...d, oneOf: [
          { type: 'string', minLength: 1 },
          { type: 'array', items: { type: 'number', minimum: -field.limit, maximum: field.limit }, minItems: 3, maxItems: 3 },
        ],
      };
    case 'record':
      return { ...ref(field, defs), ...d, default: field.required || field.absentWhenMissing === true ? undefined : {} };
    case 'list':
      return { ...d, type: 'array', items: ref(field.item, defs), minItems: field.minItems, maxItems: field.maxItems };
  }
}
