// Reading a scene file for every subcommand, one way: the bytes with a size guard, then
// decodeSceneBytes (UTF-8, the editor's rule), then parseScene. Every problem goes to stderr in
// the §1 form and the caller gets undefined (and exits 1).
import { closeSync, fstatSync, openSync, readSync } from 'node:fs';
import { errorTotal } from '../core/model/check-fields.ts';
import { decodeSceneBytes } from '../core/model/decode.ts';
import type { SceneError } from '../core/model/errors.ts';
import { LIMITS } from '../core/model/schema.ts';
import type { SceneDocument } from '../core/model/types.ts';
import { parseScene } from '../core/model/validate.ts';

export interface ReadIo {
  /** The file's bytes; throws (with a node:fs code, or FileTooLarge) when it cannot be read. */
  readFile(path: string): Uint8Array;
  stdout(line: string): void;
  stderr(line: string): void;
}

/**
 * More bytes than a scene file may have; `size` is known for a regular file only. The limit is the
 * one for a file with models (maxFileBytesWithAssets): whether models make up the bytes past
 * maxFileBytes only the text tells, and parseScene checks that.
 */
export class FileTooLarge extends Error {
  constructor(readonly size: number | undefined) {
    super(`larger than ${LIMITS.maxFileBytesWithAssets / 2 ** 20} MB, the limit for a scene file with models (${size === undefined
      ? `a device or pipe: stopped reading after ${LIMITS.maxFileBytesWithAssets + 1} bytes`
      : `${size} bytes`})`);
  }
}

const CHUNK_BYTES = 1 << 20;

/**
 * Reads at most `limit` bytes. A regular file's size comes from fstat, so a 1 GB file is refused
 * without reading a byte; a device or pipe (/dev/zero, a FIFO) has no size, so at most
 * `limit` + 1 bytes are read, and the one past the limit refuses it.
 */
export function readBoundedFile(path: string, limit: number = LIMITS.maxFileBytesWithAssets): Uint8Array {
  const fd = openSync(path, 'r');
  try {
    const stat = fstatSync(fd);
    if (stat.isDirectory()) throw Object.assign(new Error(`EISDIR: illegal operation on a directory, read '${path}'`), { code: 'EISDIR' });
    if (stat.isFile() && stat.size > limit) throw new FileTooLarge(stat.size);
    const chunks: Buffer[] = [];
    let total = 0;
    for (;;) {
      // A regular file is read in one piece (its size, plus one byte to see that it did not grow).
      const chunk = Buffer.allocUnsafe(Math.min(limit + 1 - total, stat.isFile() && stat.size > 0 ? stat.size + 1 : CHUNK_BYTES));
      const n = readSync(fd, chunk, 0, chunk.length, null);
      if (n === 0) break;
      chunks.push(n === chunk.length ? chunk : chunk.subarray(0, n));
      total += n;
      if (total > limit) throw new FileTooLarge(stat.isFile() ? total : undefined);
    }
    return chunks.length === 1 ? chunks[0]! : Buffer.concat(chunks, total);
  } finally {
    closeSync(fd);
  }
}

const count = (n: number, noun: string): string => `${n} ${noun}${n === 1 ? '' : 's'}`;

/**
 * Reads, decodes and validates `file`. On failure the errors are listed and summed up as
 * `FILE: invalid (N errors)`, followed by `, REFUSAL` when given (e.g. "nothing baked").
 */
export function readSceneFile(file: string, io: ReadIo, refusal?: string): SceneDocument | undefined {
  let bytes: Uint8Array;
  try {
    bytes = io.readFile(file);
    if (bytes.byteLength > LIMITS.maxFileBytesWithAssets) throw new FileTooLarge(bytes.byteLength);
  } catch (e) {
    io.stderr(`${file}: cannot read the file: ${readProblem(e)}`);
    return undefined;
  }
  let errors: readonly SceneError[];
  try {
    const decoded = decodeSceneBytes(bytes);
    const result = decoded.ok ? parseScene(decoded.text) : { ok: false as const, errors: [decoded.error] };
    if (result.ok) {
      for (const warning of result.warnings) io.stderr(`warning: ${String(warning)}`);
      return result.scene;
    }
    errors = result.errors;
  } catch (e) {
    // parseScene does not throw for bad input; this is a bug, but still no stack trace for users.
    io.stderr(`${file}: internal error while validating: ${e instanceof Error ? e.message : String(e)}`);
    return undefined;
  }
  for (const error of errors) io.stderr(String(error));
  io.stderr(`${file}: invalid (${count(errorTotal(errors), 'error')})${refusal === undefined ? '' : `, ${refusal}`}`);
  return undefined;
}

function readProblem(e: unknown): string {
  if (e instanceof FileTooLarge) return e.message;
  const code = (e as { code?: unknown } | null)?.code;
  switch (code) {
    case 'ENOENT': return 'no such file';
    case 'EISDIR': return 'it is a directory';
    case 'EACCES':
    case 'EPERM': return 'permission denied';
    default: return e instanceof Error ? e.message : String(e);
  }
}
