// Whether an output path names the input file: writing it would destroy the input before (or
// while) it is read. The same path after resolving symbolic links, or the same device and inode
// (a hard link, or a link elsewhere on the way), both count.
import { realpathSync, statSync } from 'node:fs';

export function isSameFile(input: string, output: string): boolean {
  let a, b;
  try {
    a = statSync(input, { bigint: true });
    b = statSync(output, { bigint: true });
  } catch {
    return false; // an output that does not exist yet cannot be the input
  }
  if (a.dev === b.dev && a.ino === b.ino) return true;
  try {
    return realpathSync(input) === realpathSync(output);
  } catch {
    return false;
  }
}

/** The refusal, naming both paths, e.g. `inbetween export-gltf: the output "a.gltf" is the input file "b.gltf" …`. */
export const sameFileMessage = (command: string, input: string, output: string, refusal: string): string =>
  `inbetween ${command}: the output ${JSON.stringify(output)} is the input file ${JSON.stringify(input)} (the same file on disk); ${refusal}, choose another output name`;
