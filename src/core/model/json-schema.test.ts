import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { sceneJsonSchema, sceneJsonSchemaText } from './json-schema.ts';
import { LIMITS } from './schema.ts';

type Json = Record<string, any>; // eslint-disable-line @typescript-eslint/no-explicit-any

describe('sceneJsonSchema', () => {
  it('docs/scene.schema.json is up to date (run `npm run schema` after changing schema.ts)', () => {
    const committed = readFileSync(new URL('../../../docs/scene.schema.json', import.meta.url), 'utf8');
    expect(committed).toBe(sceneJsonSchemaText());
  });

  it('is draft 2020-12 and describes every field of SPEC §1 with its range and default', () => {
    const s: Json = sceneJsonSchema();
    expect(s['$schema']).toBe('https://json-schema.org/draft/2020-12/schema');
    expect(s['required']).toEqual(['format', 'version', 'objects']);
    expect(s['properties'].format.const).toBe('inbetween.scene');
    expect(s['properties'].version).toMatchObject({ type: 'integer', minimum: 1, maximum: 2 });
    expect(s['properties'].fps).toMatchObject({ type: 'number', minimum: 1, maximum: 240, default: 25 });
    expect(s['properties'].objects).toMatchObject({ type: 'array', items: { $ref: '#/$defs/SceneObject' }, maxItems: LIMITS.maxObjects });
    const o = s['$defs'].SceneObject;
    expect(o.required).toEqual(['id', 'type', 'keyframes']);
    expect(o.properties.id).toMatchObject({ type: 'string', minLength: 1 });
    expect(o.properties.name).toMatchObject({ type: 'string', maxLength: 200 });
    expect(o.properties.type.enum).toEqual(['cube', 'sphere', 'cone', 'model']);
    expect(o.properties.keyframes).toMatchObject({ minItems: 1, maxItems: LIMITS.maxKeyframesPerObject });
    expect(o.additionalProperties).toBe(true);
    const i = s['$defs'].Interpolation;
    expect(i.properties.path).toEqual(expect.objectContaining({ enum: ['linear', 'catmull-rom', 'natural'], default: 'catmull-rom' }));
    expect(i.properties.rotation).toEqual(expect.objectContaining({ enum: ['euler', 'quaternion'], default: 'euler' }));
    const k = s['$defs'].Keyframe;
    expect(k.required).toEqual(['position']);
    expect(k.properties.position).toMatchObject({ type: 'array', items: { type: 'number' }, minItems: 3, maxItems: 3 });
    expect(k.properties.rotation.default).toEqual([0, 0, 0]);
    expect(k.properties.speed).toMatchObject({ minimum: 0, maximum: 1000, default: 1 });
    expect(k.properties.tangent).toMatchObject({ minimum: 0, maximum: 10, default: 1 });
    expect(k.properties.hold).toMatchObject({ minimum: 0, maximum: 3600, default: 0 });
  });

  it('gives every property a description', () => {
    const s: Json = sceneJsonSchema();
    for (const def of [s, ...Object.values(s['$defs'] as Json)]) {
      for (const [name, p] of Object.entries(def.properties as Json)) expect(p.description, name).toMatch(/\w/);
    }
  });
});
