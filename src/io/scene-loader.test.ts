// The loading pipeline and its assembler, run on the page's side (Node has no Worker): what
// arrives is exactly what the editor would have built itself.
import fc from 'fast-check';
import { IDBFactory } from 'fake-indexeddb';
import { afterEach, describe, expect, it } from 'vitest';
import { objectArb } from '../../test-support/arbitraries.ts';
import { createObject, createScene, defaultKeyframe } from '../../test-support/records.ts';
import { LIMITS } from '../core/model/schema.ts';
import { parseScene } from '../core/model/validate.ts';
import { serializeScene } from '../core/model/write.ts';
import type { ObjectId, SceneDocument, SceneObject } from '../core/model/types.ts';
import { POSE_STRIDE, SceneMotion } from '../core/motion/scene-motion.ts';
import { pathPoints, samplePaths, samplesPerSegment } from '../viewport/path-samples.ts';
import { Autosave } from './autosave.ts';
import { CHUNK_KEYS, CHUNK_OBJECTS, runHelperJob, runLoad, type ChunkPassed, type Helper, type LoadMessage, type PrepareJob } from './load-pipeline.ts';
import { loadScene, SceneAssembler, type LoadedScene, type LoadOutcome } from './scene-loader.ts';

const object = (id: string, keys: number, x = 0): SceneObject => createObject(id.length % 2 ? 'cube' : 'cone', id, id,
  Array.from({ length: keys }, (_, k) => ({ ...defaultKeyframe([x + k * 2, Math.sin(k) * 3, k % 3]), speed: 1 + (k % 4), rotation: [k * 10, 0, 0 - k * 5] })));
const sceneOf = (objects: SceneObject[]): SceneDocument => ({ ...createScene(objects), fps: 30, extra: { note: 'kept' } });
const textOf = (doc: SceneDocument) => serializeScene(doc);

async function loaded(text: string, onProgress?: (f: number) => void): Promise<LoadedScene> {
  const r = await loadScene({ kind: 'text', text }, { inPage: true, onProgress });
  if (r.kind !== 'loaded') throw new Error(JSON.stringify(r));
  return r;
}

describe('loadScene', () => {
  it('gives the document parseScene gives, with the motion, hot records and paths the editor would build', async () => {
    // Enough keys for several chunks: one object with more keys than a chunk holds, many small ones.
    const objects = [object('big', CHUNK_KEYS + 5), ...Array.from({ length: CHUNK_OBJECTS + 300 }, (_, i) => object(`o${i}`, 1 + (i % 6), i))];
    const text = textOf(sceneOf(objects));
    const fractions: number[] = [];
    const r = await loaded(text, (f) => fractions.push(f));
    const parsed = parseScene(text);
    if (!parsed.ok) throw new Error('bad test scene');
    expect(r.doc).toEqual(parsed.scene);
    expect(fractions.length).toBeGreaterThan(3);
    expect(fractions).toEqual([...fractions].sort((a, b) => a - b));
    expect(fractions.at(-1)).toBe(1);

    const reference = new SceneMotion(r.doc.objects);
    const adopted = new SceneMotion();
    adopted.adopt(r.doc.objects, r.motions, r.hot);
    for (const t of [0, 1.5, 40]) {
      const a = new Float64Array(objects.length * POSE_STRIDE), b = new Float64Array(objects.length * POSE_STRIDE);
      reference.evaluate(t, a);
      adopted.evaluate(t, b);
      expect(Array.from(b)).toEqual(Array.from(a));
    }

    const s = samplesPerSegment(objects.length);
    expect(r.paths.samples).toBe(s);
    expect(r.paths.motions).toBe(r.motions);
    let points = 0;
    for (const o of r.doc.objects) points += pathPoints(o.keyframes.length, s);
    const positions = new Float32Array(points * 3);
    const index = new Uint32Array(r.paths.index.length);
    const n = samplePaths(Array.from({ length: reference.count }, (_, i) => reference.motion(i)), s, 0, positions, 0, index, 0);
    expect(n.points).toBe(points);
    expect(n.indices).toBe(index.length);
    expect(r.paths.positions).toEqual(positions);
    expect(r.paths.index).toEqual(index);
  });

  it('an empty scene and a scene of one-key objects load too', async () => {
    expect((await loaded(textOf(createScene()))).doc.objects).toEqual([]);
    const r = await loaded(textOf(sceneOf([object('a', 1), object('b', 1)])));
    expect(r.paths.positions.length).toBe(0);
    expect(r.paths.index.length).toBe(0);
  });

  it('refuses a bad file with every error, and a file over 400 MB (the limit with models) before reading it', async () => {
    const bad = await loadScene({ kind: 'text', text: '{"format":"inbetween.scene","version":1,"objects":[{"id":"a","type":"pyramid","keyframes":[]}]}' }, { inPage: true });
    expect(bad).toEqual({ kind: 'refused', errors: [
      'objects[0].type: must be one of "cube", "sphere", "cone", "camera", "model" (got "pyramid")',
      'objects[0].keyframes: must have at least 1 keyframe (got 0)',
    ] });
    let read = false;
    const huge = { size: 470 * 2 ** 20, arrayBuffer: () => { read = true; return Promise.resolve(new ArrayBuffer(0)); } } as unknown as Blob;
    const r = await loadScene({ kind: 'file', file: huge }, { inPage: true });
    expect(r).toEqual({ kind: 'refused', errors: ['(root): the file is too large: 470 MB, more than the 400 MB a scene file with models may have (64 MB without them)'] });
    expect(read).toBe(false);
  });

  it('decodes a file by the command line\'s rule: UTF-16 is refused by name, UTF-8 with a byte order mark opens', async () => {
    const text = textOf(sceneOf([object('a', 2)]));
    const utf16 = new Uint8Array(2 + 2 * text.length);
    utf16.set([0xff, 0xfe]);
    for (let i = 0; i < text.length; i++) { utf16[2 + 2 * i] = text.charCodeAt(i) & 0xff; utf16[3 + 2 * i] = text.charCodeAt(i) >> 8; }
    await expect(loadScene({ kind: 'file', file: new Blob([utf16]) }, { inPage: true })).resolves.toEqual({ kind: 'refused', errors: [
      '(root): the file is UTF-16 (little-endian) text; scene files are UTF-8: save it as UTF-8 and open it again',
    ] });
    const bom = await loadScene({ kind: 'file', file: new Blob([new Uint8Array([0xef, 0xbb, 0xbf]), text]) }, { inPage: true });
    expect(bom.kind === 'loaded' && bom.doc.objects.map((o) => o.id)).toEqual(['a']);
    const latin1 = await loadScene({ kind: 'file', file: new Blob([text.replace('"a"', '"\u00e9"').slice(0, 40), new Uint8Array([0xe9]), '"}']) }, { inPage: true });
    expect(latin1).toEqual({ kind: 'refused', errors: ['(root): the file is not UTF-8 text (first bad byte at offset 40)'] });
  });

  it('refuses an id of 10 million characters at once, with its place', async () => {
    const text = JSON.stringify({ format: 'inbetween.scene', version: 1, objects: [{ id: 'x'.repeat(10_000_000), type: 'cube', keyframes: [{ position: [0, 0, 0] }] }] });
    await expect(loadScene({ kind: 'file', file: new Blob([text]) }, { inPage: true })).resolves.toEqual({ kind: 'refused', errors: [
      'objects[0].id: must be a string of at most 200 characters (got 10000000 characters)',
    ] });
  });

  it('refuses more than 100,000 objects and more than 100,000 keys in one object, saying so', async () => {
    const tooMany = `{"format":"inbetween.scene","version":1,"objects":[${Array.from({ length: LIMITS.maxObjects + 1 }, () => '0').join(',')}]}`;
    await expect(loadScene({ kind: 'text', text: tooMany }, { inPage: true })).resolves.toEqual({ kind: 'refused', errors: ['objects: must have at most 100000 objects (got 100001)'] });
    const key = '{"position":[0,0,0]}';
    const tooLong = `{"format":"inbetween.scene","version":1,"objects":[{"id":"a","type":"cube","keyframes":[${Array.from({ length: LIMITS.maxKeyframesPerObject + 1 }, () => key).join(',')}]}]}`;
    await expect(loadScene({ kind: 'text', text: tooLong }, { inPage: true })).resolves.toEqual({ kind: 'refused', errors: ['objects[0].keyframes: must have at most 100000 keyframes (got 100001)'] });
  });

  it('Cancel stops the load: nothing arrives after it', async () => {
    const text = textOf(sceneOf(Array.from({ length: 3 * CHUNK_OBJECTS }, (_, i) => object(`o${i}`, 3, i))));
    const control = new AbortController();
    let progress = 0;
    const r = await loadScene({ kind: 'text', text }, {
      inPage: true, signal: control.signal,
      onProgress: (f) => { progress = f; if (f > 0.3) control.abort(); },
    });
    expect(r).toEqual({ kind: 'cancelled' });
    const at = progress;
    await new Promise((resolve) => setTimeout(resolve, 50));
    expect(progress).toBe(at);
    expect(progress).toBeLessThan(1);
  });
});

/** Helpers on the page: each runs the jobs it got after the current task, the newest first if `lifo`. */
function pageHelpers(count: number, post: (m: LoadMessage) => void, order: 'fifo' | 'lifo'): Helper[] {
  return Array.from({ length: count }, () => {
    const queue: { job: PrepareJob; answer: (passed: ChunkPassed | undefined) => void }[] = [];
    return (job: PrepareJob) => new Promise<ChunkPassed | undefined>((answer) => {
      queue.push({ job, answer });
      if (queue.length === 1) {
        setTimeout(() => {
          while (queue.length > 0) {
            const next = (order === 'fifo' ? queue.shift() : queue.pop())!;
            next.answer(runHelperJob(next.job, post));
          }
        }, 0);
      }
    });
  });
}

describe('runLoad with helpers', () => {
  it('shares the chunks out, and the assembly puts chunks that come in any order in their places', async () => {
    const objects = Array.from({ length: 4 * CHUNK_OBJECTS + 7 }, (_, i) => object(`o${i}`, 1 + (i % 3), i));
    const text = textOf(sceneOf(objects));
    const alone = await loaded(text);
    for (const [helpers, order] of [[1, 'lifo'], [3, 'fifo']] as const) {
      const assembler = new SceneAssembler(undefined, helpers + 1);
      let outcome: LoadOutcome | undefined;
      const fromHelpers: number[] = [];
      const take = (m: LoadMessage) => { outcome ??= assembler.take(m); };
      const post = (m: LoadMessage) => { if (m.type === 'chunk') fromHelpers.push(m.at); take(m); };
      await runLoad({ kind: 'text', text }, take, () => new Promise((resolve) => setTimeout(resolve, 0)), pageHelpers(helpers, post, order));
      while (outcome === undefined) await new Promise((resolve) => setTimeout(resolve, 1));
      if (outcome.kind !== 'loaded') throw new Error(outcome.kind);
      // The helpers did their share, and not in order: the scene is still the one loaded alone.
      expect(fromHelpers.length).toBeGreaterThanOrEqual(Math.floor(5 / (helpers + 1)) * helpers);
      expect(outcome.doc).toEqual(alone.doc);
      expect(outcome.hot).toEqual(alone.hot);
      expect(outcome.paths.positions).toEqual(alone.paths.positions);
      expect(outcome.paths.index).toEqual(alone.paths.index);
      expect(outcome.motions.map((m) => [m.source.id, m.durationSec, Array.from(m.pieceShape), Array.from(m.storedPieces)])).toEqual(alone.motions.map((m) => [m.source.id, m.durationSec, Array.from(m.pieceShape), Array.from(m.storedPieces)]));
      expect(outcome.times.workers).toBe(helpers + 1);
    }
  });

  /** Runs a load with `helpers` page helpers to its outcome, and says whether 'end' came. */
  async function withHelpers(text: string, helpers: number): Promise<{ outcome: LoadOutcome; ended: boolean; chunks: number }> {
    const assembler = new SceneAssembler(undefined, helpers + 1);
    let outcome: LoadOutcome | undefined;
    let ended = false, chunks = 0;
    const take = (m: LoadMessage) => {
      if (m.type === 'end') ended = true;
      if (m.type === 'chunk') chunks++;
      outcome ??= assembler.take(m);
    };
    await runLoad({ kind: 'text', text }, take, () => new Promise((resolve) => setTimeout(resolve, 0)), pageHelpers(helpers, take, 'fifo'));
    while (outcome === undefined) await new Promise((resolve) => setTimeout(resolve, 1));
    return { outcome, ended, chunks };
  }

  it('chunks of plain records travel packed, others as JSON text; either way the page gets parseScene\'s records, key order included', async () => {
    const plain = Array.from({ length: 2 * CHUNK_OBJECTS }, (_, i) => object(`o${i}`, 2 + (i % 3), i));
    // The second chunk holds one object of another shape (an orientation): that chunk goes as JSON.
    const mixed = plain.map((o, i) => (i === CHUNK_OBJECTS + 3 ? { ...o, orientation: { mode: 'path' as const, bank: 0.5 } } : o));
    for (const [objects, kinds] of [[plain, ['packed', 'packed']], [mixed, ['packed', 'json']]] as const) {
      const text = textOf(sceneOf([...objects]));
      const assembler = new SceneAssembler(undefined, 2);
      const sent: string[] = [];
      let outcome: LoadOutcome | undefined;
      const take = (m: LoadMessage) => {
        if (m.type === 'chunk') sent[m.at / CHUNK_OBJECTS] = typeof m.objects === 'string' ? 'json' : 'packed';
        outcome ??= assembler.take(m);
      };
      await runLoad({ kind: 'text', text }, take, () => new Promise((resolve) => setTimeout(resolve, 0)), pageHelpers(1, take, 'fifo'));
      while (outcome === undefined) await new Promise((resolve) => setTimeout(resolve, 1));
      if (outcome.kind !== 'loaded') throw new Error(outcome.kind);
      const parsed = parseScene(text);
      if (!parsed.ok) throw new Error('bad test scene');
      expect(sent).toEqual(kinds);
      expect(outcome.doc.objects).toStrictEqual(parsed.scene.objects);
      expect(JSON.stringify(outcome.doc.objects)).toBe(JSON.stringify(parsed.scene.objects));
    }
  });

  it('the workers check the objects of their chunks: a bad object anywhere refuses the file with every error parseScene lists', async () => {
    const objects = Array.from({ length: 4 * CHUNK_OBJECTS }, (_, i) => object(`o${i}`, 2, i));
    const json = JSON.parse(textOf(sceneOf(objects))) as { objects: Record<string, unknown>[] };
    // In the loading worker's first chunk, in a helper's chunk (the second), a rule beyond the
    // schema (speeds that never arrive) in the last chunk, and an id twice across chunks.
    json.objects[5]!['type'] = 'pyramid';
    (json.objects[CHUNK_OBJECTS + 1]!['keyframes'] as Record<string, unknown>[])[1]!['speed'] = -2;
    for (const k of json.objects[4 * CHUNK_OBJECTS - 1]!['keyframes'] as Record<string, unknown>[]) k['speed'] = 0;
    json.objects[3 * CHUNK_OBJECTS]!['id'] = 'o2';
    const text = JSON.stringify(json);
    const expected = parseScene(text);
    if (expected.ok) throw new Error('the test file should be refused');
    for (const helpers of [0, 1, 3]) {
      const { outcome, ended } = await withHelpers(text, helpers);
      expect(outcome).toEqual({ kind: 'refused', errors: expected.errors.map(String) });
      expect(ended).toBe(false);
    }
    // Each refusal alone, in a helper's chunk only: the file is refused all the same.
    const one = JSON.parse(textOf(sceneOf(objects))) as { objects: Record<string, unknown>[] };
    (one.objects[CHUNK_OBJECTS + 7]!['keyframes'] as Record<string, unknown>[])[0]!['position'] = [0, Number.MAX_VALUE, 0];
    const { outcome } = await withHelpers(JSON.stringify(one), 1);
    expect(outcome).toEqual({ kind: 'refused', errors: [`objects[${CHUNK_OBJECTS + 7}].keyframes[0].position[1]: must be a number from -1000000000 to 1000000000 (got 1.7976931348623157e+308)`] });
    // A key twice in an object (found in the text, once the helpers have their chunks).
    const late = 2 * CHUNK_OBJECTS + CHUNK_OBJECTS / 2; // in the third chunk
    const twice = textOf(sceneOf(objects)).replace(`"id": "o${late}"`, `"id": "o${late}", "id": "o${late}"`);
    const parsed = parseScene(twice);
    if (parsed.ok) throw new Error('the test file should be refused');
    expect(parsed.errors.map(String)).toEqual([expect.stringMatching(new RegExp(`^objects\\[${late}\\]: duplicate key "id" at line \\d+`))]);
    expect((await withHelpers(twice, 1)).outcome).toEqual({ kind: 'refused', errors: parsed.errors.map(String) });
  });

  it('a look-at target in another chunk: the chunks\' checks pass as the whole check does', async () => {
    const objects = Array.from({ length: 3 * CHUNK_OBJECTS }, (_, i) => object(`o${i}`, 2, i));
    const json = JSON.parse(textOf(sceneOf(objects))) as { objects: Record<string, unknown>[] };
    json.objects[2 * CHUNK_OBJECTS + 3]!['orientation'] = { mode: 'look-at', target: 'o1' };
    json.objects[4]!['orientation'] = { mode: 'look-at', target: `o${2 * CHUNK_OBJECTS + 9}` };
    const text = JSON.stringify(json);
    const whole = parseScene(text);
    if (!whole.ok) throw new Error(whole.errors.join('\n'));
    const { outcome, ended, chunks } = await withHelpers(text, 2);
    if (outcome.kind !== 'loaded') throw new Error(JSON.stringify(outcome));
    expect(ended).toBe(true);
    expect(chunks).toBe(3);
    expect(outcome.doc).toEqual(whole.scene);
    // A target that names no object, in a helper's chunk: refused with its place.
    json.objects[CHUNK_OBJECTS + 2]!['orientation'] = { mode: 'look-at', target: 'nobody' };
    const refused = await withHelpers(JSON.stringify(json), 2);
    expect(refused.outcome).toEqual({ kind: 'refused', errors: [`objects[${CHUNK_OBJECTS + 2}].orientation.target: no object with id "nobody"`] });
  });

  it('a big file is parsed a chunk at a time (split-objects.ts): broken text in any chunk, or an id twice in one, refuses it with parseScene\'s errors', async () => {
    const objects = Array.from({ length: 3 * CHUNK_OBJECTS }, (_, i) => object(`o${i}`, 2, i));
    const good = textOf(sceneOf(objects));
    const cases = [
      // A number that is not JSON, in a helper's chunk and in the last (the loading worker's own).
      good.replace(`"id": "o${CHUNK_OBJECTS + 3}"`, `"id": "o${CHUNK_OBJECTS + 3}", "hold": 01`),
      good.replace(`"id": "o${3 * CHUNK_OBJECTS - 2}"`, `"id": "o${3 * CHUNK_OBJECTS - 2}",, "x": 1`),
      // A bracket missing inside an object: its chunk's text does not parse.
      good.replace(`"id": "o${CHUNK_OBJECTS + 9}"`, `"id": "o${CHUNK_OBJECTS + 9}", "extra": [1, 2`),
      // The same id twice in one chunk (each chunk checks its records, not their ids).
      good.replace(`"id": "o${CHUNK_OBJECTS + 20}"`, `"id": "o${CHUNK_OBJECTS + 21}"`),
      // A key twice outside the objects (the loading worker scans that part of the text).
      good.replace('"fps": 30', '"fps": 30, "fps": 24'),
    ];
    for (const text of cases) {
      expect(text).not.toBe(good);
      const expected = parseScene(text);
      if (expected.ok) throw new Error('the test file should be refused');
      for (const helpers of [0, 2]) expect((await withHelpers(text, helpers)).outcome).toEqual({ kind: 'refused', errors: expected.errors.map(String) });
    }
  });

  it('files the split does not take are read whole: the same document or the same errors', async () => {
    const objects = Array.from({ length: CHUNK_OBJECTS + 10 }, (_, i) => object(`o${i}`, 2, i));
    const json = JSON.parse(textOf(sceneOf(objects))) as Record<string, unknown>;
    const v1 = JSON.stringify({ ...json, version: 1 });
    const escaped = JSON.stringify(json).replace('"objects":', '"obj\\u0065cts":');
    const twice = JSON.stringify(json).replace('"objects":', '"objects":[],"objects":');
    const newer = JSON.stringify({ ...json, version: 99 });
    for (const text of [v1, escaped, twice, newer]) {
      const expected = parseScene(text);
      const { outcome } = await withHelpers(text, 1);
      if (expected.ok) {
        if (outcome.kind !== 'loaded') throw new Error(JSON.stringify(outcome));
        expect(outcome.doc).toEqual(expected.scene);
      } else expect(outcome).toEqual({ kind: 'refused', errors: expected.errors.map(String) });
    }
    expect(parseScene(escaped).ok).toBe(true);
    expect(parseScene(v1).ok).toBe(true);
  });

  it('any file, whole or broken: the split load gives what parseScene gives (the document, or every error)', async () => {
    // Files of two and more chunks with random objects, look-at targets across chunks, an id taken
    // twice, and text broken at a random place (a character deleted, doubled or replaced).
    const random = fc.sample(fc.tuple(
      fc.array(objectArb(1, 4), { minLength: CHUNK_OBJECTS + 5, maxLength: CHUNK_OBJECTS + 40 }),
      fc.nat(), fc.nat(), fc.constantFrom('none', 'target', 'id twice', 'delete', 'double', '}', ']', ',', '"', '0'),
      fc.boolean(),
    ), { numRuns: 30, seed: 17 });
    for (const [records, at, other, how, pretty] of random) {
      const objects = records.map((o, i) => ({ ...o, id: `o${i}` as ObjectId }));
      if (how === 'target') objects[at % objects.length] = { ...objects[at % objects.length]!, orientation: { mode: 'look-at', target: other % 3 === 0 ? 'nobody' : `o${other % objects.length}`, bank: 0 } };
      if (how === 'id twice') objects[at % objects.length] = { ...objects[at % objects.length]!, id: `o${other % objects.length}` as ObjectId };
      let text = pretty ? textOf(sceneOf(objects)) : JSON.stringify(JSON.parse(textOf(sceneOf(objects))));
      const i = at % text.length;
      if (how === 'delete') text = text.slice(0, i) + text.slice(i + 1);
      else if (how === 'double') text = text.slice(0, i + 1) + text.slice(i);
      else if (how.length === 1) text = text.slice(0, i) + how + text.slice(i + 1);
      const expected = parseScene(text);
      const { outcome } = await withHelpers(text, at % 2);
      if (expected.ok) {
        if (outcome.kind !== 'loaded') throw new Error(`${how} at ${i}: ${JSON.stringify(outcome).slice(0, 500)}`);
        expect(outcome.doc).toEqual(expected.scene);
      } else expect(outcome, `${how} at ${i}`).toEqual({ kind: 'refused', errors: expected.errors.map(String) });
    }
  });

  it('a helper that fails fails the load', async () => {
    const text = textOf(sceneOf(Array.from({ length: 3 * CHUNK_OBJECTS }, (_, i) => object(`o${i}`, 2, i))));
    const assembler = new SceneAssembler();
    let outcome: LoadOutcome | undefined;
    const take = (m: LoadMessage) => { outcome ??= assembler.take(m); };
    const broken: Helper = (job) => Promise.resolve(runHelperJob({ ...job, objects: '[{"id":' }, take));
    await runLoad({ kind: 'text', text }, take, async () => {}, [broken]);
    expect(outcome?.kind).toBe('failed');
  });
});

describe('runLoad from the autosave', () => {
  const global = globalThis as { indexedDB?: IDBFactory };
  afterEach(() => { delete global.indexedDB; });

  it('restores what the autosave wrote, with the session; none and unreadable when so', async () => {
    const factory = new IDBFactory();
    global.indexedDB = factory;
    const messages: LoadMessage[] = [];
    await runLoad({ kind: 'autosave' }, (m) => messages.push(m));
    expect(messages).toEqual([{ type: 'none' }]);

    const a = await Autosave.open({ indexedDB: factory, delayMs: 1, watchPage: false });
    if (!a) throw new Error('no autosave');
    const doc = sceneOf([object('a', 3), object('b', 2)]);
    a.schedule(doc, { fileName: 'x.inbetween.json', dirty: true });
    a.flush();
    while (a.stats.committed < 1) await new Promise((resolve) => setTimeout(resolve, 1));
    const r = await loadScene({ kind: 'autosave' }, { inPage: true });
    if (r.kind !== 'loaded') throw new Error(r.kind);
    expect(r.doc).toEqual(doc);
    expect(r.session).toEqual({ fileName: 'x.inbetween.json', dirty: true, leftovers: false, generation: 1 });

    a.schedule({ ...doc, objects: [{ ...doc.objects[0]!, keyframes: [] }] }, { fileName: 'x', dirty: true });
    a.flush();
    while (a.stats.committed < 2) await new Promise((resolve) => setTimeout(resolve, 1));
    await expect(loadScene({ kind: 'autosave' }, { inPage: true })).resolves.toEqual({ kind: 'unreadable' });
    a.close();
  });
});
