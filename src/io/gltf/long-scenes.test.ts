// Long and large scenes (issue 11 items 9 and 10): the glTF export evaluates the scene once per
// frame, refuses what it cannot write correctly with a message that gives the numbers, and what
// it does write near the limits passes the Khronos validator.
import { mkdtempSync, rmSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { validateBytes } from 'gltf-validator';
import { afterAll, afterEach, describe, expect, it, vi } from 'vitest';
import { createObject, createScene, key } from '../../../test-support/records.ts';
import { LIMITS } from '../../core/model/schema.ts';
import type { Keyframe, SceneDocument, SceneObject } from '../../core/model/types.ts';
import { SceneMotion, frameCount } from '../../core/motion/index.ts';
import { runExportGltf } from '../../cli/export-gltf.ts';
import { nodeIo } from '../../cli/validate.ts';
import type { GltfJson } from './document.ts';
import { exportGltf, timeAccessorProblem } from './index.ts';

const HOUR = 3600; // the longest hold one key may have

/** `objects` cubes that each hold 24 keys for an hour: 86,400 s, the longest scene allowed. */
function dayLongScene(fps: number, objects = 1): SceneDocument {
  const keys: Keyframe[] = Array.from({ length: 24 }, () => key([0, 0, 0], { hold: HOUR }));
  const list: SceneObject[] = Array.from({ length: objects }, (_, i) => ({ ...createObject('cube', `cube-${i}`), keyframes: keys }));
  return createScene(list, fps);
}

function moving(count: number): SceneDocument {
  const objects = Array.from({ length: count }, (_, i) => ({
    ...createObject((['cube', 'sphere', 'cone'] as const)[i % 3]!, `o-${i}`),
    keyframes: [key([i, 0, 0], { speed: 2 }), key([i, 4, 3], { speed: 2, rotation: [0, 90, 0] })],
  }));
  return createScene(objects);
}

afterEach(() => vi.restoreAllMocks());

describe('glTF export cost', () => {
  it('evaluates the whole scene once per sample, not once more per object', () => {
    const doc = moving(300);
    const frames = frameCount(new SceneMotion(doc.objects).durationSec, doc.fps);
    const evaluate = vi.spyOn(SceneMotion.prototype, 'evaluate');
    const r = exportGltf(doc);
    expect(r.ok).toBe(true);
    // The old export evaluated the scene again for every object's node (frames + 300 here).
    expect(evaluate).toHaveBeenCalledTimes(frames);
  });
});

describe('glTF export of long scenes', () => {
  it(`refuses more than ${LIMITS.maxFrames.toLocaleString('en-US')} samples with the numbers and an fps that fits`, () => {
    const r = exportGltf(dayLongScene(25));
    expect(r.ok).toBe(false);
    if (r.ok) return;
    expect(r.message).toBe('the export would have 2,160,001 samples (86,400 s at 25 fps); the limit is 1,000,000 samples per export: use at most 11.5 fps, or shorten the scene');
  });

  it('writes a day-long scene at 11 fps (950,401 samples) that the validator accepts, its time accessor running from 0 to 86,400 s', async () => {
    const r = exportGltf(dayLongScene(11), { format: 'glb' });
    if (!r.ok) throw new Error(r.message);
    expect(r.frameCount).toBe(950_401);
    const report = await validateBytes(r.bytes, { maxIssues: 20 });
    expect(report.issues.messages).toEqual([]);
    expect(report.issues.numErrors).toBe(0);
    const view = new DataView(r.bytes.buffer, r.bytes.byteOffset, r.bytes.byteLength);
    const jsonLength = view.getUint32(12, true);
    const json = JSON.parse(new TextDecoder().decode(r.bytes.subarray(20, 20 + jsonLength))) as GltfJson;
    const input = json.accessors![json.animations![0]!.samplers[0]!.input]!;
    expect(input).toMatchObject({ count: 950_401, min: [0], max: [86_400] });
    // Every sample time strictly above the one before, as float32 in the file.
    const binAt = 20 + jsonLength + 8;
    const times = new Float32Array(r.bytes.buffer.slice(r.bytes.byteOffset + binAt + json.bufferViews![input.bufferView]!.byteOffset, r.bytes.byteOffset + binAt + json.bufferViews![input.bufferView]!.byteOffset + 950_401 * 4));
    let increasing = true;
    for (let f = 1; f < times.length; f++) if (!(times[f]! > times[f - 1]!)) increasing = false;
    expect(increasing).toBe(true);
    expect(times[times.length - 1]).toBe(86_400);
  }, 120_000);

  it('finds where float32 sample times stop increasing (just past 2^23 samples at 1025 fps), and passes times that increase', () => {
    // From t = 8192 s float32 steps are 2^-10 s, wider than 1 / 1025 s: neighbours round together.
    const fps = 1025;
    const times = new Float32Array(8_500_000);
    for (let f = 0; f < times.length; f++) times[f] = f / fps;
    expect(timeAccessorProblem(times, fps)).toMatch(/^float32 sample times stop increasing at sample 8,39\d,\d{3} \(819\d\.\d+ s at 1025 fps\): glTF times must strictly increase/);
    expect(timeAccessorProblem(times.subarray(0, 8_390_000), fps)).toBeUndefined();
  });

  it('refuses, before allocating, a .glb past the 4 GiB its 32-bit length can state', () => {
    const r = exportGltf(dayLongScene(11, 200));
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.message).toMatch(/^200 objects × 950,401 samples at 11 fps: the \.glb would be 5,3\d\d,\d{3},\d{3} bytes, more than the 4,294,967,295 its 32-bit length can state/);
  });

  it('refuses a .gltf whose base64 text would pass what a JavaScript string can hold, and suggests .glb', () => {
    const r = exportGltf(dayLongScene(11, 20), { format: 'gltf' });
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.message).toMatch(/^20 objects × 950,401 samples at 11 fps: the \.gltf would be [\d,]+ characters of text .* more than the 536,870,888 a JavaScript string can hold: export \.glb instead/);
  });
});

describe('inbetween export-gltf of a long scene', () => {
  const dir = mkdtempSync(join(tmpdir(), 'inbetween-long-'));
  afterAll(() => rmSync(dir, { recursive: true, force: true }));

  it('exits 1 with the message and writes nothing', async () => {
    const file = join(dir, 'day.inbetween.json');
    const out = join(dir, 'day.glb');
    const err: string[] = [];
    const io = { ...nodeIo, readFile: () => new TextEncoder().encode(JSON.stringify(dayLongScene(25))), stdout: () => {}, stderr: (l: string) => { err.push(l); } };
    expect(await runExportGltf([file, '-o', out], io)).toBe(1);
    expect(err).toEqual([`${file}: the export would have 2,160,001 samples (86,400 s at 25 fps); the limit is 1,000,000 samples per export: use at most 11.5 fps, or shorten the scene; nothing exported`]);
    expect(existsSync(out)).toBe(false);
  });
});
