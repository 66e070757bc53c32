// Output files are replaced atomically: the bytes go to a temporary file beside the target (same
// directory, so the same file system), are fsynced, and the temporary file is renamed over the
// target. A reader, a crash or a full disk sees either the old file or the complete new one, never
// a truncated one; on any failure the temporary file is removed and the old target is untouched.
// A target that is not a regular file (/dev/null, /dev/stdout, a FIFO) is written directly: a
// rename would replace the device or pipe itself with a file.
import * as nodeFs from 'node:fs';
import { randomBytes } from 'node:crypto';
import { basename, dirname, join } from 'node:path';

/** The file-system calls used, so that tests can inject a failing one (a full disk mid-write). */
export type AtomicFs = Pick<typeof nodeFs,
  'openSync' | 'writeSync' | 'fsyncSync' | 'closeSync' | 'renameSync' | 'unlinkSync' | 'statSync' | 'fchmodSync' | 'realpathSync'>;

/** An output file being written: `write` any number of times, then `commit`, or `abort`. */
export class AtomicFile {
  /** Where the bytes go until `commit`; the target itself when it is a device or pipe. */
  readonly temp: string;
  readonly target: string;
  readonly #direct: boolean;
  #fd: number | undefined;
  #bytes = 0;

  /** Opens the temporary file. A target that is a symbolic link is replaced where it points. */
  constructor(target: string, private readonly fs: AtomicFs = nodeFs) {
    const existing = statOrUndefined(target, fs);
    this.#direct = existing !== undefined && !existing.isFile() && !existing.isDirectory();
    if (this.#direct) {
      this.target = this.temp = target;
      this.#fd = fs.openSync(target, 'w');
      return;
    }
    this.target = existing === undefined ? target : fs.realpathSync.native(target);
    this.temp = join(dirname(this.target), `.${basename(this.target)}.${process.pid}-${randomBytes(4).toString('hex')}.tmp`);
    this.#fd = fs.openSync(this.temp, 'wx', 0o666);
    try {
      // Replacing a file keeps its permissions, as writing into it would have.
      if (existing?.isFile()) fs.fchmodSync(this.#fd, existing.mode & 0o7777);
    } catch (e) {
      this.abort();
      throw e;
    }
  }

  /** False for a device or pipe, which is written directly. */
  get replacesFile(): boolean {
    return !this.#direct;
  }

  get bytesWritten(): number {
    return this.#bytes;
  }

  /** Writes all of `data`: writeSync may write less than asked, so loop on the count it returns. */
  write(data: string | Uint8Array): void {
    if (this.#fd === undefined) throw new Error('the output file is already closed');
    const bytes = typeof data === 'string' ? Buffer.from(data, 'utf8') : data;
    for (let done = 0; done < bytes.byteLength;) done += this.fs.writeSync(this.#fd, bytes, done, bytes.byteLength - done);
    this.#bytes += bytes.byteLength;
  }

  /** fsync, close, rename over the target, then fsync the folder so the rename itself is durable. */
  commit(): void {
    try {
      const fd = this.#fd;
      if (fd === undefined) throw new Error('the output file is already closed');
      if (!this.#direct) this.fs.fsyncSync(fd); // a pipe or device cannot be fsynced
      this.#fd = undefined;
      this.fs.closeSync(fd);
      if (this.#direct) return;
      this.fs.renameSync(this.temp, this.target);
    } catch (e) {
      this.abort();
      throw e;
    }
    syncFolder(dirname(this.target), this.fs);
  }

  /** Closes and removes the temporary file; the target stays as it was. Never throws. */
  abort(): void {
    if (this.#fd !== undefined) {
      try { this.fs.closeSync(this.#fd); } catch { /* already failing: the removal below is what matters */ }
      this.#fd = undefined;
    }
    if (this.#direct) return;
    try { this.fs.unlinkSync(this.temp); } catch { /* gone already (renamed, or never created) */ }
  }
}

/** Writes `bytes` to `target` atomically; throws (after cleaning up) if it cannot. */
export function writeFileAtomic(target: string, bytes: Uint8Array, fs: AtomicFs = nodeFs): void {
  const file = new AtomicFile(target, fs);
  try {
    file.write(bytes);
  } catch (e) {
    file.abort();
    throw e;
  }
  file.commit();
}

function statOrUndefined(path: string, fs: AtomicFs): nodeFs.Stats | undefined {
  try {
    return fs.statSync(path);
  } catch {
    return undefined;
  }
}

function syncFolder(folder: string, fs: AtomicFs): void {
  let fd: number | undefined;
  try {
    fd = fs.openSync(folder, 'r');
    fs.fsyncSync(fd);
  } catch {
    // Some file systems refuse to fsync a folder; the file's own bytes are already synced.
  } finally {
    if (fd !== undefined) try { fs.closeSync(fd); } catch { /* nothing left to do */ }
  }
}
