// The Khronos sample models the tests read (fixtures/, with their licences in fixtures/README.md),
// and bigger models built from them with glTF Transform. Test code only.
import { readFileSync } from 'node:fs';
import { Document, Logger, WebIO, type GLTF } from '@gltf-transform/core';
import { ALL_EXTENSIONS, KHRTextureBasisu } from '@gltf-transform/extensions';
import { draco, meshopt } from '@gltf-transform/functions';
import draco3d from 'draco3d';
import { MeshoptDecoder } from 'meshoptimizer/decoder';
import { MeshoptEncoder } from 'meshoptimizer/encoder';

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

export type Compression = 'draco' | 'meshopt';

/**
 * A sample model as a GLB compressed by glTF Transform's own draco() or meshopt() (the encoders
 * of draco3d and meshoptimizer, in Node): the compressed test models are made here from the
 * Khronos originals, never stored.
 */
export async function compressedSample(name: SampleName, compression: Compression): Promise<Uint8Array> {
  return compressModel(new TextEncoder().encode(JSON.stringify(sampleJson(name))), compression);
}

/** `model` (a GLB, or a self-contained glTF's text) as a GLB compressed by glTF Transform's draco() or meshopt(). */
export async function compressModel(model: Uint8Array, compression: Compression): Promise<Uint8Array> {
  const io = new WebIO().registerExtensions(ALL_EXTENSIONS).registerDependencies({
    'draco3d.encoder': await draco3d.createEncoderModule(),
    'draco3d.decoder': await draco3d.createDecoderModule(),
    'meshopt.encoder': MeshoptEncoder,
    'meshopt.decoder': MeshoptDecoder,
  }).setLogger(new Logger(Logger.Verbosity.SILENT));
  await MeshoptEncoder.ready;
  await MeshoptDecoder.ready;
  const isGlb = model[0] === 0x67 && model[1] === 0x6c && model[2] === 0x54 && model[3] === 0x46;
  const doc = isGlb ? await io.readBinary(model)
    : await io.readJSON({ json: JSON.parse(new TextDecoder().decode(model)) as GLTF.IGLTF, resources: {} });
  await doc.transform(compression === 'draco' ? draco() : meshopt({ encoder: MeshoptEncoder }));
  return io.writeBinary(doc);
}

/**
 * BoxTextured with its texture as KTX2/Basis (KHR_texture_basisu): fixtures/BoxTextured-logo.ktx2
 * is the sample's own PNG encoded by Basis Universal (see fixtures/README.md).
 */
export async function ktx2Sample(): Promise<Uint8Array> {
  const io = new WebIO().registerExtensions(ALL_EXTENSIONS).setLogger(new Logger(Logger.Verbosity.SILENT));
  const doc = await io.readJSON({ json: sampleJson('BoxTextured') as unknown as GLTF.IGLTF, resources: {} });
  const ktx2 = new Uint8Array(readFileSync(new URL('./fixtures/BoxTextured-logo.ktx2', import.meta.url)));
  doc.createExtension(KHRTextureBasisu).setRequired(true);
  for (const texture of doc.getRoot().listTextures()) texture.setImage(ktx2).setMimeType('image/ktx2').setURI('logo.ktx2');
  return io.writeBinary(doc);
}

/** BoxTextured without its texture: what the view would draw if the texture were lost. */
export async function untexturedSample(): Promise<Uint8Array> {
  const io = new WebIO().registerExtensions(ALL_EXTENSIONS).setLogger(new Logger(Logger.Verbosity.SILENT));
  const doc = await io.readJSON({ json: sampleJson('BoxTextured') as unknown as GLTF.IGLTF, resources: {} });
  for (const material of doc.getRoot().listMaterials()) material.setBaseColorTexture(null);
  for (const texture of doc.getRoot().listTextures()) texture.dispose();
  return io.writeBinary(doc);
}

/** How many triangles `sphereModel(lon, lat)` has: two per quad, one per quad at each pole. */
export const sphereTriangles = (lon: number, lat: number): number => 2 * lon * (lat - 1);

/**
 * A UV sphere of radius 1, `lon` × `lat` quads (`sphereTriangles` triangles, no degenerate one),
 * with unit normals, UVs and BoxTextured's PNG as its texture: a big model with the cost of a real
 * one (every triangle small on screen, unlike one large triangle repeated). Made in the test or
 * bench that needs it, never stored: 1,000 × 501 is 1,000,000 triangles, a GLB of ~28 MB.
 */
export async function sphereModel(lon: number, lat: number): Promise<Uint8Array> {
  const columns = lon + 1, rows = lat + 1;
  const position = new Float32Array(columns * rows * 3);
  const normal = new Float32Array(columns * rows * 3);
  const uv = new Float32Array(columns * rows * 2);
  for (let r = 0; r < rows; r++) {
    const phi = (Math.PI * r) / lat;
    for (let c = 0; c < columns; c++) {
      const theta = (2 * Math.PI * c) / lon;
      const i = r * columns + c;
      const x = Math.sin(phi) * Math.cos(theta), y = Math.cos(phi), z = Math.sin(phi) * Math.sin(theta);
      position.set([x, y, z], i * 3);
      normal.set([x, y, z], i * 3);
      uv.set([c / lon, r / lat], i * 2);
    }
  }
  const indices = new Uint32Array(sphereTriangles(lon, lat) * 3);
  let k = 0;
  for (let r = 0; r < lat; r++) {
    for (let c = 0; c < lon; c++) {
      const a = r * columns + c, b = a + 1, d = a + columns, e = d + 1;
      if (r > 0) { indices[k++] = a; indices[k++] = b; indices[k++] = d; }
      if (r < lat - 1) { indices[k++] = b; indices[k++] = e; indices[k++] = d; }
    }
  }
  const doc = new Document();
  const buffer = doc.createBuffer();
  const accessor = (type: 'VEC2' | 'VEC3' | 'SCALAR', array: Float32Array | Uint32Array) => doc.createAccessor().setType(type).setArray(array).setBuffer(buffer);
  const png = sampleJson('BoxTextured') as { images: { uri: string }[] };
  const image = Uint8Array.from(atob(png.images[0]!.uri.split(',')[1]!), (ch) => ch.charCodeAt(0));
  const texture = doc.createTexture('logo').setImage(image).setMimeType('image/png');
  const material = doc.createMaterial('globe').setBaseColorTexture(texture).setRoughnessFactor(0.8).setMetallicFactor(0);
  const primitive = doc.createPrimitive().setMaterial(material).setIndices(accessor('SCALAR', indices))
    .setAttribute('POSITION', accessor('VEC3', position)).setAttribute('NORMAL', accessor('VEC3', normal)).setAttribute('TEXCOORD_0', accessor('VEC2', uv));
  const mesh = doc.createMesh('sphere').addPrimitive(primitive);
  doc.createScene(`Sphere ${sphereTriangles(lon, lat)}`).addChild(doc.createNode('sphere').setMesh(mesh));
  return new WebIO().writeBinary(doc);
}
