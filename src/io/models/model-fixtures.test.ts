// The big test model the import timing uses (bench/models.bench.ts) is a real one: the Khronos
// validator finds no error in it, the importer counts its triangles, none of them is degenerate,
// every normal is unit length and every UV in [0, 1].
import { WebIO } from '@gltf-transform/core';
import { validateBytes } from 'gltf-validator';
import { describe, expect, it } from 'vitest';
import { sphereModel, sphereTriangles } from './model-fixtures.ts';
import { readModel } from './read-model.ts';

describe('sphereModel', () => {
  it('is a valid, non-degenerate textured sphere of the triangles it says', async () => {
    const glb = await sphereModel(40, 21);
    expect(sphereTriangles(40, 21)).toBe(1600);
    const report = await validateBytes(glb);
    expect(report.issues.messages.filter((m) => m.severity === 0)).toEqual([]);
    const read = await readModel([{ name: 'sphere.glb', bytes: glb }]);
    if (!read.ok) throw new Error(read.errors.join('\n'));
    expect([read.info.triangles, read.info.textures]).toEqual([1600, 1]);

    const primitive = (await new WebIO().readBinary(glb)).getRoot().listMeshes()[0]!.listPrimitives()[0]!;
    // glTF Transform's TypedArray type does not resolve for the linter: read the arrays as what they are.
    const p = primitive.getAttribute('POSITION')!.getArray() as Float32Array;
    const n = primitive.getAttribute('NORMAL')!.getArray() as Float32Array;
    const uv = primitive.getAttribute('TEXCOORD_0')!.getArray() as Float32Array;
    const idx = primitive.getIndices()!.getArray() as Uint32Array;
    let smallest = Infinity;
    for (let t = 0; t < idx.length; t += 3) {
      const [a, b, c] = [idx[t]! * 3, idx[t + 1]! * 3, idx[t + 2]! * 3];
      const u = [p[b]! - p[a]!, p[b + 1]! - p[a + 1]!, p[b + 2]! - p[a + 2]!];
      const v = [p[c]! - p[a]!, p[c + 1]! - p[a + 1]!, p[c + 2]! - p[a + 2]!];
      const cross = [u[1]! * v[2]! - u[2]! * v[1]!, u[2]! * v[0]! - u[0]! * v[2]!, u[0]! * v[1]! - u[1]! * v[0]!];
      smallest = Math.min(smallest, Math.hypot(...cross) / 2);
    }
    expect(smallest).toBeGreaterThan(1e-4);
    for (let i = 0; i < n.length; i += 3) expect(Math.hypot(n[i]!, n[i + 1]!, n[i + 2]!)).toBeCloseTo(1, 5);
    expect(Math.min(...uv)).toBeGreaterThanOrEqual(0);
    expect(Math.max(...uv)).toBeLessThanOrEqual(1);
  });
});
