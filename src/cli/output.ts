// stdout and stderr for the command line, with backpressure. A bake can be gigabytes: a
// writeSync on a non-blocking pipe writes only what fits (65,536 bytes) and throws EAGAIN when
// the pipe is full, so the old loop lost or repeated data. Here every chunk goes through the
// stream's own write(), which queues and orders bytes, and `write` waits for the previous chunk to
// be flushed before it returns, so at most two chunks are held in memory and none is lost. The
// process ends only after `finish` has seen the last byte out (bin/inbetween.mjs sets the exit
// code, it never calls process.exit), so a slow reader gets everything.

/** The reader went away (EPIPE, `| head`) or the output cannot be written (ENOSPC, EIO). */
export class OutputFailed extends Error {
  constructor(readonly reason: NodeJS.ErrnoException) {
    super(reason.message);
  }

  /** A reader that stopped early is not a failure of ours: the command ends quietly. */
  get readerQuit(): boolean {
    return this.reason.code === 'EPIPE' || this.reason.code === 'ERR_STREAM_DESTROYED';
  }
}

export class StreamOutput {
  #failure: OutputFailed | undefined;
  #flushed: Promise<void> = Promise.resolve();

  constructor(private readonly stream: NodeJS.WritableStream) {
    // Without a listener, a write error (EPIPE) would be thrown from the event loop.
    stream.on('error', (e: NodeJS.ErrnoException) => this.#fail(e));
  }

  get failure(): OutputFailed | undefined {
    return this.#failure;
  }

  /** A line, queued in order behind everything written before; not waited for. */
  line(text: string): void {
    this.#flushed = this.#send(`${text}\n`);
  }

  /** Raw output: waits until the previous chunk is out, then queues this one. Throws OutputFailed. */
  async write(chunk: string): Promise<void> {
    await this.#flushed;
    if (this.#failure) throw this.#failure;
    this.#flushed = this.#send(chunk);
  }

  /** Resolves when every byte queued so far is out, or the output has failed. */
  async finish(): Promise<OutputFailed | undefined> {
    await this.#flushed;
    return this.#failure;
  }

  /** Never rejects: a failure is recorded and reported by `write` and `finish`. */
  #send(text: string): Promise<void> {
    if (this.#failure) return Promise.resolve();
    return new Promise((resolve) => {
      const done = (e?: Error | null): void => {
        if (e) this.#fail(e);
        resolve();
      };
      try {
        // A file (SyncWriteStream) throws from write() itself; sockets and pipes call back.
        this.stream.write(text, done);
      } catch (e) {
        done(e as Error);
      }
    });
  }

  #fail(e: NodeJS.ErrnoException): void {
    this.#failure ??= new OutputFailed(e);
  }
}
