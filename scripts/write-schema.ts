// `npm run schema`: writes docs/scene.schema.json from src/core/model/schema.ts, atomically (a
// temporary file renamed over it), like every file the command line writes.
import { fileURLToPath } from 'node:url';
import { writeFileAtomic } from '../src/cli/atomic-write.ts';
import { sceneJsonSchemaText } from '../src/core/model/json-schema.ts';

const target = fileURLToPath(new URL('../docs/scene.schema.json', import.meta.url));
writeFileAtomic(target, new TextEncoder().encode(sceneJsonSchemaText()));
console.log(`wrote ${target}`);
