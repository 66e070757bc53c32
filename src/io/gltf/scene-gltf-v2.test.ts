// Version 2 in the glTF export: a scale channel for objects whose keys set a scale, and the keys'
// colours as documented node extras (glTF 2.0 cannot animate a material colour without
// KHR_animation_pointer). The Khronos validator must report no errors.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { validateBytes } from 'gltf-validator';
import { describe, expect, it } from 'vitest';
import { parseScene } from '../../core/model/validate.ts';
import { LOOK_STRIDE, SceneMotion } from '../../core/motion/index.ts';
import { buildGltf, exportGltf } from './index.ts';

function fixture() {
  const r = parseScene(readFileSync(join(import.meta.dirname, '..', '..', 'cli', 'fixtures', 'scale-color.inbetween.json'), 'utf8'));
  if (!r.ok) throw new Error('fixture must be valid');
  return r.scene;
}

// vitest types its asymmetric matchers as any; inside a literal they are just values to compare.
const closeTo = (n: number): unknown => expect.closeTo(n, 9);

describe('glTF export, version 2', () => {
  it('adds a uniform scale channel sampled from the engine, and the colour keys as node extras', () => {
    const doc = fixture();
    const built = buildGltf(doc);
    if (!built.ok) throw new Error(built.message);
    const { json, bin } = built.parts;
    const channels = json.animations![0]!.channels;
    expect(channels.map((c) => `${c.target.node}.${c.target.path}`)).toEqual(['0.translation', '0.rotation', '0.scale', '1.translation', '1.rotation']);
    const sampler = json.animations![0]!.samplers[channels[2]!.sampler]!;
    const accessor = json.accessors![sampler.output]!;
    const view = json.bufferViews![accessor.bufferView]!;
    const values = new Float32Array(bin.buffer.slice(bin.byteOffset + view.byteOffset + (accessor.byteOffset ?? 0), bin.byteOffset + view.byteOffset + (accessor.byteOffset ?? 0) + accessor.count * 12));
    const motion = new SceneMotion(doc.objects);
    const looks = new Float64Array(2 * LOOK_STRIDE);
    for (let f = 0; f < accessor.count; f++) {
      motion.evaluateLooks(f / doc.fps, looks);
      for (let k = 0; k < 3; k++) expect(values[f * 3 + k]).toBeCloseTo(looks[0]!, 5);
    }
    expect(values[0]).toBe(1);
    expect(values[(accessor.count - 1) * 3]).toBe(3);
    expect(json.nodes![0]!.scale).toEqual([1, 1, 1]);
    expect(json.nodes![0]!.extras!['inbetweenColor']).toEqual({
      interpolation: 'linear-rgb',
      keys: [{ arrival: 0, departure: 0, color: '#000000' }, { arrival: closeTo(2), departure: closeTo(2.5), color: '#ffffff' }],
    });
    expect(json.nodes![1]!.extras!['inbetweenColor']).toBeUndefined();
    expect(json.nodes![1]!.scale).toBeUndefined();
  });

  for (const format of ['glb', 'gltf'] as const) {
    it(`as .${format}: the Khronos validator reports no errors and no warnings`, async () => {
      const out = exportGltf(fixture(), { format });
      if (!out.ok) throw new Error('export refused');
      const report = await validateBytes(out.bytes);
      expect(report.issues.messages).toEqual([]);
      expect(report.issues.numErrors).toBe(0);
    });
  }
});
