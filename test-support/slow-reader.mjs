// A slow consumer for command-line pipe tests: reads its stdin 4 KB at a time, pausing after each
// read, and copies every byte to the file named by its argument. A writer that ignores partial
// writes or EAGAIN loses data against it; one that honours backpressure does not.
import { closeSync, openSync, readSync, writeSync } from 'node:fs';

const [target, pauseMs = '1'] = process.argv.slice(2);
const out = openSync(target, 'w');
const buffer = Buffer.alloc(4096);
const pause = new Int32Array(new SharedArrayBuffer(4));
for (;;) {
  let n;
  try {
    n = readSync(0, buffer, 0, buffer.length, null);
  } catch (e) {
    if (e.code !== 'EAGAIN') throw e;
    n = -1;
  }
  if (n === 0) break;
  for (let done = 0; done < n;) done += writeSync(out, buffer, done, n - done);
  Atomics.wait(pause, 0, 0, Number(pauseMs));
}
closeSync(out);
