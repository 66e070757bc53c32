// The decoder files the build carries (issue 15): the ones the app uses and no others. three's
// DRACOLoader and KTX2Loader name default files that the app never loads (vite.config.ts,
// dropUnusedDecoders); the Basis glue served is ours, which evaluates no string. The browser tests
// of Draco, meshopt and KTX2 models (models, models-ktx2) show the kept files are the ones used.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { stringEvaluation } from '../scripts/basis-transcoder-patch.ts';

const assets = fileURLToPath(new URL('../dist/assets/', import.meta.url));
const decoders = () => readdirSync(assets).filter((f) => /^(draco|basis)_/.test(f)).sort();
const named = (re: RegExp) => decoders().filter((f) => re.test(f));

describe('the decoders in the build', () => {
  it('one Basis glue, ours, making no code from strings, and one Basis wasm', () => {
    const glue = named(/^basis_transcoder-[\w-]+\.js$/);
    expect(glue).toHaveLength(1);
    expect(stringEvaluation(readFileSync(assets + glue[0]!, 'utf8'))).toEqual([]);
    expect(named(/^basis_transcoder-[\w-]+\.wasm$/)).toHaveLength(1);
  });

  it('Draco: three\'s glTF build for the view and draco3d\'s for glTF Transform, not three\'s general build', () => {
    const sizes = Object.fromEntries(decoders().map((f) => [f, statSync(assets + f).size]));
    console.log(`decoder files in the build: ${JSON.stringify(sizes)}`);
    // three's general Draco build: its asm.js decoder (~719 kB), wasm and wrapper.
    expect(named(/^draco_decoder-[\w-]+\.js$/)).toEqual([]);
    expect(named(/^draco_wasm_wrapper-[\w-]+\.js$/)).toHaveLength(1);
    // three's glTF Draco wasm (view) and draco3d's (glTF Transform: import, validate, export).
    expect(named(/^draco_decoder-[\w-]+\.wasm$/)).toHaveLength(2);
    expect(named(/^draco_decoder_nodejs-[\w-]+\.js$/)).toHaveLength(1);
  });
});
