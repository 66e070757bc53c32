// Reading a scene file for a subcommand: the file, then parseScene; every problem goes to stderr
// in the §1 form and the caller gets undefined (and exits 1).
import { parseScene } from '../core/model/validate.ts';
import type { SceneDocument } from '../core/model/types.ts';
import type { ValidateIo } from './validate.ts';

/** `refusal` ends the summary line, e.g. "nothing baked". */
export function readSceneFile(file: string, io: ValidateIo, refusal: string): SceneDocument | undefined {
  let text: string;
  try {
    text = io.readFile(file);
  } catch (e) {
    io.stderr(`${file}: cannot read the file: ${(e as { code?: string }).code === 'ENOENT' ? 'no such file' : String((e as Error).message ?? e)}`);
    return undefined;
  }
  const result = parseScene(text);
  if (!result.ok) {
    for (const error of result.errors) io.stderr(String(error));
    io.stderr(`${file}: invalid (${result.errors.length} error${result.errors.length === 1 ? '' : 's'}), ${refusal}`);
    return undefined;
  }
  for (const warning of result.warnings) io.stderr(`warning: ${String(warning)}`);
  return result.scene;
}
