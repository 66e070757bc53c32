import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { AviMjpegWriter, frameRateRational } from './avi.ts';

const dir = mkdtempSync(join(tmpdir(), 'inbetween-avi-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

/** JPEG frames made by ffmpeg's test pattern, one file each. */
function jpegFrames(count: number, width: number, height: number): Uint8Array[] {
  const sub = mkdtempSync(join(dir, 'frames-'));
  execFileSync('ffmpeg', ['-v', 'error', '-f', 'lavfi', '-i', `testsrc=size=${width}x${height}:rate=10`, '-frames:v', String(count), '-q:v', '5', join(sub, 'f%03d.jpg')]);
  return readdirSync(sub).sort().map((f) => new Uint8Array(readFileSync(join(sub, f))));
}

function probe(file: string) {
  const out = execFileSync('ffprobe', ['-v', 'error', '-show_streams', '-show_format', '-count_frames', '-of', 'json', file], { encoding: 'utf8' });
  return JSON.parse(out) as { streams: Record<string, string | number>[]; format: Record<string, string> };
}

describe('AVI (MJPEG) writer', () => {
  it.each([[25, 26], [30, 7], [12.5, 5]])('at %s fps with %s frames ffprobe reads codec, size, frame count and duration', (fps, count) => {
    const w = new AviMjpegWriter(96, 64, fps);
    for (const f of jpegFrames(count, 96, 64)) w.add(f);
    const file = join(dir, `t-${fps}.avi`);
    writeFileSync(file, w.bytes());
    const info = probe(file);
    expect(info.streams).toHaveLength(1);
    const s = info.streams[0]!;
    expect(s.codec_name).toBe('mjpeg');
    expect([s.width, s.height]).toEqual([96, 64]);
    expect(Number(s.nb_read_frames)).toBe(count);
    const [num, den] = String(s.r_frame_rate).split('/').map(Number);
    expect(num! / den!).toBeCloseTo(fps, 9);
    const { rate, scale } = frameRateRational(fps);
    expect(rate / scale).toBe(fps);
    expect(Number(info.format.duration)).toBeCloseTo(count / fps, 2);
    expect(info.format.format_name).toBe('avi');
    // ffmpeg decodes every frame without complaint.
    expect(execFileSync('ffmpeg', ['-v', 'error', '-i', file, '-f', 'null', '-'], { encoding: 'utf8' })).toBe('');
  });

  it('refuses a frame that is not JPEG and sizes that are not positive', () => {
    expect(() => new AviMjpegWriter(0, 10, 25)).toThrow(RangeError);
    expect(() => new AviMjpegWriter(10, 10, 25).add(new Uint8Array([1, 2, 3, 4]))).toThrow(/not a JPEG/);
  });
});
