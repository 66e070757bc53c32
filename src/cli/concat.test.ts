// `inbetween concat`'s command line: it starts through commandOptions like the other commands,
// so --help, the messages for bad arguments, the usage after them and the exit codes are the
// same as theirs. No video is read here: every case stops at the arguments or at the first part.
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { CONCAT_USAGE, runConcat } from './concat.ts';

const dir = mkdtempSync(join(tmpdir(), 'inbetween-concat-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

async function concat(...args: string[]) {
  const out: string[] = [];
  const err: string[] = [];
  const code = await runConcat(args, { readFile: () => new Uint8Array(), stdout: (l) => out.push(l), stderr: (l) => err.push(l) });
  return { code, out, err };
}

describe('inbetween concat arguments', () => {
  it.each(['--help', '-h'])('%s prints the usage on stdout, exit 0', async (flag) => {
    expect(await concat(flag)).toEqual({ code: 0, out: [CONCAT_USAGE], err: [] });
  });

  it.each([
    [[], 'no output given (-o OUT.mp4 or -o OUT.webm)'],
    [['a.mp4', '-o'], 'no output given (-o OUT.mp4 or -o OUT.webm)'],
    [['a.mp4', '--output='], 'no output given (-o OUT.mp4 or -o OUT.webm)'],
    [['a.mp4', '-o', 'joined.mov'], '-o: the file name must end in .mp4 or .webm (got "joined.mov")'],
    [['-o', 'joined.mp4'], 'no parts given'],
    [['a.mp4', '--loop', '-o', 'joined.mp4'], 'unknown option --loop'],
    [['a.mp4', '-ojoined.mp4'], 'unknown option -ojoined.mp4'],
  ])('%j: exit 1 with the message and the usage', async (args, message) => {
    expect(await concat(...args)).toEqual({ code: 1, out: [], err: [`inbetween concat: ${message}`, CONCAT_USAGE] });
  });

  it('refuses an output that is one of the parts, without the usage, writing nothing', async () => {
    const part = join(dir, 'part.mp4');
    writeFileSync(part, 'not a video');
    const r = await concat(part, '-o', part);
    expect(r.code).toBe(1);
    expect(r.err).toEqual([`inbetween concat: the output ${JSON.stringify(part)} is the input file ${JSON.stringify(part)} (the same file on disk); nothing joined, choose another output name`]);
  });

  it('takes -o, --output and --output=, and after -- a part whose name starts with "-"', async () => {
    // Run in the folder, so the part's name as given starts with "-".
    const cwd = process.cwd();
    process.chdir(dir);
    try {
      writeFileSync('-odd.mp4', 'not a video');
      for (const args of [['-o', 'j.mp4', '--', '-odd.mp4'], ['--output', 'j.webm', '--', '-odd.mp4'], ['--output=j.mp4', '--', '-odd.mp4']]) {
        expect(await concat(...args), args.join(' ')).toEqual({
          code: 1, out: [],
          err: ['inbetween concat: -odd.mp4: not an MP4 or WebM video with a video track (concat joins the MP4 and WebM parts of `inbetween render`); nothing joined'],
        });
      }
    } finally {
      process.chdir(cwd);
    }
  });
});
