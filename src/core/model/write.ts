// Writing a scene file: fields in schema order, every field explicit (defaults written out),
// unknown fields (`extra`) merged back at their level after the known ones.
import { encodeBase64 } from './base64.ts';
import { copyJson } from './check-fields.ts';
import type { Field, RecordField } from './schema-dsl.ts';
import { sceneSchema } from './schema.ts';
import type { SceneDocument } from './types.ts';

type JsonObject = Record<string, unknown>;

/** The document as the plain §1 object (what the automation surface's `getScene()` returns). */
export function toSceneJson(doc: SceneDocument): JsonObject {
  return writeRecord(sceneSchema, doc as unknown as JsonObject);
}

/** The file text: 2-space JSON, number triples on one line, ending in a newline. */
export function serializeScene(doc: SceneDocument): string {
  return `${compactNumberArrays(JSON.stringify(toSceneJson(doc), null, 2))}\n`;
}

function writeRecord(field: RecordField, value: JsonObject | undefined): JsonObject {
  const v = value ?? {};
  const out: JsonObject = {};
  for (const [name, f] of Object.entries(field.fields)) {
    const written = writeField(f, v[name], v);
    // Optional fields without a default that are not set stay out of the file.
    if (written !== undefined) out[name] = written;
  }
  const extra = v['extra'];
  if (typeof extra === 'object' && extra !== null) {
    for (const key of Object.keys(extra)) {
      // A known field always wins over an extra of the same name.
      if (Object.hasOwn(field.fields, key)) continue;
      Object.defineProperty(out, key, {
        value: copyJson((extra as JsonObject)[key]), enumerable: true, writable: true, configurable: true,
      });
    }
  }
  return out;
}

function writeField(field: Field, value: unknown, owner: JsonObject): unknown {
  if (value === undefined) {
    if (field.kind === 'string' && field.defaultFrom !== undefined) return owner[field.defaultFrom];
    if (field.kind === 'record') return field.absentWhenMissing === true ? undefined : writeRecord(field, undefined);
    if ('default' in field && field.default !== undefined) {
      return Array.isArray(field.default) ? [...field.default] : field.default;
    }
    return undefined;
  }
  switch (field.kind) {
    case 'record': return writeRecord(field, value as JsonObject);
    case 'list': return (value as readonly JsonObject[]).map((item) => writeRecord(field.item, item));
    case 'vec3': return [...(value as readonly number[])];
    case 'id-or-point': return typeof value === 'string' ? value : [...(value as readonly number[])];
    case 'bytes': return encodeBase64(value as Uint8Array);
    default: return value;
  }
}

// JSON.stringify never puts a raw line break inside a string, so a "[" followed by a line break
// and numbers one per line can only be an array of numbers.
const NUM = String.raw`-?\d+(?:\.\d+)?(?:[eE][+-]?\d+)?`;
const NUMBER_ARRAY = new RegExp(String.raw`\[\n\s*(${NUM}(?:,\n\s*${NUM})*)\n\s*\]`, 'g');

function compactNumberArrays(json: string): string {
  return json.replace(NUMBER_ARRAY, (_m, body: string) => `[${body.split(/,\n\s*/).join(', ')}]`);
}
