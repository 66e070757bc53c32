// The Basis transcoder the editor serves (src/viewport/vendor/basis) runs without evaluating
// strings (issue 15: KTX2 textures under the CSP). Node's vm with `codeGeneration: { strings:
// false }` applies the same rule as the page's CSP without 'unsafe-eval': eval and the Function
// constructor throw an EvalError, WebAssembly still compiles.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import vm from 'node:vm';
import { describe, expect, it } from 'vitest';
import { patchBasisTranscoder, stringEvaluation } from './basis-transcoder-patch.ts';

const require = createRequire(import.meta.url);
const threeJs = readFileSync(require.resolve('three/examples/jsm/libs/basis/basis_transcoder.js'), 'utf8');
const wasm = readFileSync(require.resolve('three/examples/jsm/libs/basis/basis_transcoder.wasm'));
const served = readFileSync(new URL('../src/viewport/vendor/basis/basis_transcoder.js', import.meta.url), 'utf8');
const ktx2 = new Uint8Array(readFileSync(new URL('../src/io/models/fixtures/BoxTextured-logo.ktx2', import.meta.url)));

/** The part of the embind module the test calls. */
interface BasisModule {
  initializeBasis(): void;
  KTX2File: new (bytes: Uint8Array) => {
    getWidth(): number; getHeight(): number; startTranscoding(): number;
    getImageTranscodedSizeInBytes(level: number, layer: number, face: number, format: number): number;
    transcodeImage(dst: Uint8Array, level: number, layer: number, face: number, format: number, flags: number, channel0: number, channel1: number): number;
    close(): void; delete(): void;
  };
}

const RGBA32 = 13; // basis_universal's transcoder_texture_format::cTFRGBA32

/** Runs transcoder `source` in a context that may or may not make code from strings, and transcodes the test texture's level 0 to RGBA. */
async function transcode(source: string, strings: boolean): Promise<{ width: number; height: number; rgba: Uint8Array }> {
  const context = vm.createContext({}, { codeGeneration: { strings, wasm: true } });
  vm.runInContext(`${source}\n;globalThis.BASIS = BASIS;`, context);
  const start = (context as { BASIS: (m: object) => Promise<unknown> }).BASIS;
  const module = await new Promise<BasisModule>((resolve, reject) => {
    const m = { wasmBinary: wasm, onRuntimeInitialized: () => resolve(m as unknown as BasisModule), onAbort: reject };
    start(m).catch(reject);
  });
  module.initializeBasis();
  const file = new module.KTX2File(ktx2);
  try {
    expect(file.startTranscoding()).toBeTruthy();
    const rgba = new Uint8Array(file.getImageTranscodedSizeInBytes(0, 0, 0, RGBA32));
    expect(file.transcodeImage(rgba, 0, 0, 0, RGBA32, 0, -1, -1)).toBeTruthy();
    return { width: file.getWidth(), height: file.getHeight(), rgba };
  } finally {
    file.close();
    file.delete();
  }
}

describe('the Basis transcoder the editor serves', () => {
  it('evaluates no string (three\'s own does, twice)', () => {
    expect(stringEvaluation(served)).toEqual([]);
    expect(stringEvaluation(threeJs)).toHaveLength(2);
  });

  it('transcodes the KTX2 test texture where strings may not become code, to the same pixels as three\'s', async () => {
    const ours = await transcode(served, false);
    expect([ours.width, ours.height]).toEqual([256, 256]);
    expect(ours.rgba.length).toBe(256 * 256 * 4);
    const theirs = await transcode(threeJs, true);
    expect(Buffer.from(ours.rgba).equals(Buffer.from(theirs.rgba))).toBe(true);
    // The texture is the logo, not one flat colour.
    expect(new Set(ours.rgba.filter((_, i) => i % 4 === 0)).size).toBeGreaterThan(20);
  });

  it('three\'s own transcoder fails under the same rule (what the CSP did to KTX2 textures)', async () => {
    await expect(transcode(threeJs, false)).rejects.toThrow(/Code generation from strings disallowed/);
  });

  it('is the patch of the installed three\'s (`npm run vendor:basis` after a three upgrade)', () => {
    expect(served).toBe(patchBasisTranscoder(threeJs));
  });

  it('the patch refuses a transcoder whose replaced code has changed', () => {
    const changed = threeJs.replace('var returns=argTypes[0].name!=="void";', 'var returns=!argTypes[0].isVoid;');
    expect(changed).not.toBe(threeJs);
    expect(() => patchBasisTranscoder(changed)).toThrow(/embind invokers .* is not the code this patch was written for/);
  });
});
