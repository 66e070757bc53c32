import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { sceneJsonSchema, sceneJsonSchemaText } from './json-schema.ts';
import { LIMITS } from './schema.ts';

/** The value at `path` inside the schema, undefined where there is none; expect checks what it is. */
const at = (schema: unknown, ...path: string[]): unknown =>
  path.reduce<unknown>((v, key) => (typeof v === 'object' && v !== null ? (v as Record<string, unknown>)[key] : undefined), schema);

describe('sceneJsonSchema', () => {
  it('docs/scene.schema.json is up to date (run `npm run schema` after changing schema.ts)', () => {
    const committed = readFileSync(new URL('../../../docs/scene.schema.json', import.meta.url), 'utf8');
    expect(committed).toBe(sceneJsonSchemaText());
  });

  it('is draft 2020-12 and describes every field of SPEC §1 with its range and default', () => {
    const s = sceneJsonSchema();
    expect(s['$schema']).toBe('https://json-schema.org/draft/2020-12/schema');
    expect(s['required']).toEqual(['format', 'version', 'objects']);
    expect(at(s, 'properties', 'format', 'const')).toBe('inbetween.scene');
    expect(at(s, 'properties', 'version')).toMatchObject({ type: 'integer', minimum: 1, maximum: 2 });
    expect(at(s, 'properties', 'fps')).toMatchObject({ type: 'number', minimum: 1, maximum: 240, default: 25 });
    expect(at(s, 'properties', 'objects')).toMatchObject({ type: 'array', items: { $ref: '#/$defs/SceneObject' }, maxItems: LIMITS.maxObjects });
    const o = at(s, '$defs', 'SceneObject');
    expect(at(o, 'required')).toEqual(['id', 'type', 'keyframes']);
    expect(at(o, 'properties', 'id')).toMatchObject({ type: 'string', minLength: 1 });
    expect(at(o, 'properties', 'name')).toMatchObject({ type: 'string', maxLength: 200 });
    expect(at(o, 'properties', 'type', 'enum')).toEqual(['cube', 'sphere', 'cone', 'camera', 'model']);
    expect(at(o, 'properties', 'keyframes')).toMatchObject({ minItems: 1, maxItems: LIMITS.maxKeyframesPerObject });
    expect(at(o, 'additionalProperties')).toBe(true);
    const i = at(s, '$defs', 'Interpolation');
    expect(at(i, 'properties', 'path')).toEqual(expect.objectContaining({ enum: ['linear', 'catmull-rom', 'natural', 'centripetal'], default: 'catmull-rom' }));
    expect(at(i, 'properties', 'rotation')).toEqual(expect.objectContaining({ enum: ['euler', 'quaternion'], default: 'euler' }));
    const k = at(s, '$defs', 'Keyframe');
    expect(at(k, 'required')).toEqual(['position']);
    expect(at(k, 'properties', 'position')).toMatchObject({ type: 'array', items: { type: 'number' }, minItems: 3, maxItems: 3 });
    expect(at(k, 'properties', 'rotation', 'default')).toEqual([0, 0, 0]);
    expect(at(k, 'properties', 'speed')).toMatchObject({ minimum: 0, maximum: 1000, default: 1 });
    expect(at(k, 'properties', 'tangent')).toMatchObject({ minimum: 0, maximum: 10, default: 1 });
    expect(at(k, 'properties', 'hold')).toMatchObject({ minimum: 0, maximum: 3600, default: 0 });
  });

  it('gives every property a description', () => {
    const s = sceneJsonSchema();
    for (const def of [s, ...Object.values(s['$defs'] as Record<string, unknown>)]) {
      for (const [name, p] of Object.entries(at(def, 'properties') as Record<string, unknown>)) expect(at(p, 'description'), name).toMatch(/\w/);
    }
  });
});
