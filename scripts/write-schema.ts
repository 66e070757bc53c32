// `npm run schema`: writes docs/scene.schema.json from src/core/model/schema.ts.
import { writeFileSync } from 'node:fs';
import { sceneJsonSchemaText } from '../src/core/model/json-schema.ts';

const target = new URL('../docs/scene.schema.json', import.meta.url);
writeFileSync(target, sceneJsonSchemaText());
console.log(`wrote ${target.pathname}`);
