// The Khronos sample models the tests read (fixtures/, with their licences in fixtures/README.md),
// and bigger models built from them with glTF Transform. Test code only.
import { readFileSync } from 'node:fs';
import { Document, WebIO } from '@gltf-transform/core';

export type SampleName = 'Box' | 'BoxTextured' | 'BoxAnimated' | 'RiggedSimple';
export const SAMPLES: readonly SampleName[] = ['Box', 'BoxTextured', 'BoxAnimated', 'RiggedSimple'];

export const sampleFile = (name: SampleName): { name: string; bytes: Uint8Array } => ({
  name: `${name}.gltf`,
  bytes: new Uint8Array(readFileSync(new URL(`./fixtures/${name}.gltf`, import.meta.url))),
});

export const sampleJson = (name: SampleName): Record<string, unknown> =>
  JSON.parse(new TextDecoder().decode(sampleFile(name).bytes)) as Record<string, unknown>;

/** A GLB of `triangles` triangles (3 vertices, indices repeated) drawn by `nodes` nodes sharing the mesh. */
export async function manyTriangles(triangles: number, nodes: number): Promise<Uint8Array> {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const position = doc.createAccessor().setType('VEC3').setArray(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0])).setBuffer(buffer);
  const indices = doc.createAccessor().setType('SCALAR').setArray(new Uint32Array(triangles * 3).map((_, i) => i % 3)).setBuffer(buffer);
  const mesh = doc.createMesh('many').addPrimitive(doc.createPrimitive().setAttribute('POSITION', position).setIndices(indices));
  const scene = doc.createScene('Many');
  for (let i = 0; i < nodes; i++) scene.addChild(doc.createNode(`n${i}`).setMesh(mesh).setTranslation([i, 0, 0]));
  return new WebIO().writeBinary(doc);
}
