// `npm run vendor:basis`: writes src/viewport/vendor/basis/basis_transcoder.js, three's Basis
// transcoder glue with embind's string-built functions replaced by closures
// (scripts/basis-transcoder-patch.ts says why and how). Run it again after upgrading three; its
// test (scripts/basis-transcoder-patch.test.ts) fails while the committed file is out of date.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';
import { writeFileAtomic } from '../src/cli/atomic-write.ts';
import { patchBasisTranscoder } from './basis-transcoder-patch.ts';

const source = createRequire(import.meta.url).resolve('three/examples/jsm/libs/basis/basis_transcoder.js');
const target = fileURLToPath(new URL('../src/viewport/vendor/basis/basis_transcoder.js', import.meta.url));
writeFileAtomic(target, new TextEncoder().encode(patchBasisTranscoder(readFileSync(source, 'utf8'))));
console.log(`wrote ${target} from ${source}`);
