import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { checkMigrations, migrate, MIGRATIONS, objectsNeedNoMigration, type Migration } from './migrations.ts';
import { CURRENT_VERSION } from './types.ts';
import { parseScene, validateSceneJson } from './validate.ts';

type Json = Record<string, unknown>;
const FIXTURES = new URL('../../cli/fixtures/', import.meta.url);

// A pretend history: version 0 called keyframes "keys" and speed "velocity"; version -1 had no fps.
// It ends in the real step from version 1 to 2.
const TEST_STEPS: readonly Migration[] = [
  {
    from: -1,
    description: 'fps becomes explicit',
    up: (json) => ({ ...json, fps: 25 }),
  },
  {
    from: 0,
    description: 'keys → keyframes, velocity → speed',
    up: (json) => ({
      ...json,
      objects: (json['objects'] as Json[]).map(({ keys, ...o }) => ({
        ...o,
        keyframes: (keys as Json[]).map(({ velocity, ...k }) => ({ ...k, speed: velocity })),
      })),
    }),
  },
  ...MIGRATIONS,
];

const v0 = {
  format: 'inbetween.scene',
  version: 0,
  objects: [{ id: 'a', type: 'cube', keys: [{ position: [1, 2, 3], velocity: 4 }] }],
};

describe('migrate', () => {
  it('the real list is well formed and leads from version 1 to 2', () => {
    expect(checkMigrations(MIGRATIONS)).toEqual([]);
    expect(CURRENT_VERSION).toBe(2);
    expect(MIGRATIONS.map((s) => s.from)).toEqual([1]);
  });

  it('runs the steps from the file version up to the current one', () => {
    const r = migrate(v0, TEST_STEPS);
    expect(r).toEqual({
      ok: true, from: 0,
      json: { format: 'inbetween.scene', version: 2, objects: [{ id: 'a', type: 'cube', keyframes: [{ position: [1, 2, 3], speed: 4 }] }] },
    });
    const older = migrate({ ...v0, version: -1 }, TEST_STEPS);
    expect(older.ok && older.json['fps']).toBe(25);
    expect(older.ok && older.json['version']).toBe(2);
  });

  it('leaves the input unchanged and current files alone', () => {
    const before = JSON.stringify(v0);
    migrate(v0, TEST_STEPS);
    expect(JSON.stringify(v0)).toBe(before);
    const current = { version: 2 };
    expect(migrate(current, TEST_STEPS)).toEqual({ ok: true, json: current, from: 2 });
  });

  it('refuses a newer version, naming both versions', () => {
    const r = migrate({ version: 3 });
    expect(!r.ok && String(r.error)).toBe('version: version 3 is newer than this editor reads (2); update Inbetween');
  });

  it('refuses an older version without a path', () => {
    const r = migrate({ version: 0 });
    expect(!r.ok && String(r.error)).toBe(
      'version: version 0 is older than this editor reads (2) and cannot be migrated: there is no migration from version 0');
    const gap = migrate({ version: -2 }, TEST_STEPS);
    expect(!gap.ok && gap.error.message).toMatch(/no migration from version -2$/);
  });

  it('refuses a missing or non-integer version', () => {
    const cases: [unknown, string][] = [
      [undefined, 'version: is missing (must be an integer; this editor reads version 2)'],
      [1.5, 'version: must be an integer (got 1.5)'],
      ['1', 'version: must be an integer (got "1")'],
      [null, 'version: must be an integer (got null)'],
      [Infinity, 'version: must be an integer (got Infinity, a number too large to store)'],
    ];
    for (const [version, message] of cases) {
      const r = migrate(version === undefined ? {} : { version });
      expect(!r.ok && String(r.error)).toBe(message);
    }
  });

  it('reports a step that throws or gives no object, without throwing', () => {
    const throwing: Migration[] = [{ from: 0, description: 'boom', up: () => { throw new Error('no objects'); } }, ...MIGRATIONS];
    const r = migrate({ version: 0 }, throwing);
    expect(!r.ok && String(r.error)).toBe('version: could not migrate from version 0 to 1 (boom): no objects');
    const empty: Migration[] = [{ from: 0, description: 'nothing', up: () => null as unknown as Json }, ...MIGRATIONS];
    expect(migrate({ version: 0 }, empty).ok).toBe(false);
  });

  it('checkMigrations finds gaps, duplicates and steps past the current version', () => {
    const step = (from: number): Migration => ({ from, description: '', up: (j) => j });
    expect(checkMigrations(TEST_STEPS)).toEqual([]);
    expect(checkMigrations([step(0), step(0)])).toContain('step 1: a second step from version 0');
    expect(checkMigrations([step(-3), step(0)])).toContain('step 1: from 0 does not follow -3');
    expect(checkMigrations([step(0), step(1), step(2)])).toContain('step 2: from 2 is not below the current version 2');
    expect(checkMigrations([step(-1)])).toContain('the last step must lead to version 2');
  });
});

describe('reading old files', () => {
  it('validates the migrated document and warns that it was migrated', () => {
    const r = validateSceneJson(v0, { migrations: TEST_STEPS });
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.scene.version).toBe(2);
    expect(r.scene.objects[0]?.keyframes[0]?.speed).toBe(4);
    expect(r.warnings.map(String)).toEqual(['version: migrated from version 0 to 2; saving writes version 2']);
  });

  it('reports errors in the migrated document with current paths', () => {
    const bad = { ...v0, objects: [{ id: 'a', type: 'cube', keys: [{ position: [1, 2, 3], velocity: -1 }] }] };
    const r = parseScene(JSON.stringify(bad), { migrations: TEST_STEPS });
    expect(!r.ok && r.errors.map(String)).toEqual(['objects[0].keyframes[0].speed: must be a number from 0 to 1000 (got -1)']);
  });

  it('stops at a newer version and lists nothing else but a wrong format', () => {
    const r = validateSceneJson({ format: 'x', version: 7, fps: -1, objects: 'none' });
    expect(!r.ok && r.errors.map(String)).toEqual([
      'format: must be "inbetween.scene" (got "x")',
      'version: version 7 is newer than this editor reads (2); update Inbetween',
    ]);
  });

  it('checks the rest of a file whose version is malformed', () => {
    const r = validateSceneJson({ format: 'inbetween.scene', version: '1', fps: -1, objects: [] });
    expect(!r.ok && r.errors.map(String)).toEqual([
      'version: must be an integer (got "1")',
      'fps: must be a number from 1 to 240 (got -1)',
    ]);
  });
});

describe('version 1 → 2 (SPEC §7)', () => {
  const v1 = {
    format: 'inbetween.scene', version: 1, fps: 30, note: 'kept',
    objects: [{ id: 'a', type: 'cube', keyframes: [{ position: [1, 2, 3], speed: 2 }, { position: [4, 5, 6], hold: 1, label: 'x' }] }],
  };

  it('reads a version-1 file unchanged, as version 2, without a warning', () => {
    const r = validateSceneJson(v1);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.warnings).toEqual([]);
    expect(r.scene.version).toBe(2);
    const again = validateSceneJson({ ...v1, version: 2 });
    expect(again.ok && again.scene).toEqual(r.scene);
    // Nothing version 2 adds appears in a migrated file.
    const k = r.scene.objects[0]!.keyframes;
    expect(k.map((x) => [x.scale, x.color])).toEqual([[undefined, undefined], [undefined, undefined]]);
    expect(r.scene.background).toBeUndefined();
    expect(r.scene.exportHelpers).toBeUndefined();
  });

  it('every fixture and the demo read the same as version 1 and as version 2', () => {
    for (const name of readdirSync(FIXTURES)) {
      const text = readFileSync(new URL(name, FIXTURES), 'utf8');
      let json: Json;
      try { json = JSON.parse(text) as Json; } catch { continue; }
      if (json['version'] !== 1) continue;
      const a = validateSceneJson(json), b = validateSceneJson({ ...json, version: 2 });
      expect(a.ok, name).toBe(b.ok);
      if (a.ok && b.ok) expect(a.scene, name).toEqual(b.scene);
      else if (!a.ok && !b.ok) expect(a.errors.map(String), name).toEqual(b.errors.map(String));
    }
  });

  it('says when a file\'s objects need no migration (a big file\'s workers then check them as written)', () => {
    expect(objectsNeedNoMigration(CURRENT_VERSION)).toBe(true);
    expect(objectsNeedNoMigration(1)).toBe(true); // version 2 leaves the objects as they are
    const steps: Migration[] = [
      { from: 1, description: 'keeps them', keepsObjects: true, up: (json) => ({ ...json }) },
      { from: 2, description: 'renames a field of every object', up: (json) => ({ ...json }) },
    ];
    expect(objectsNeedNoMigration(2, steps, 3)).toBe(false);
    expect(objectsNeedNoMigration(1, steps, 3)).toBe(false);
    expect(objectsNeedNoMigration(3, steps, 3)).toBe(true);
    for (const v of [0, 4, 1.5, '2', undefined]) expect(objectsNeedNoMigration(v, steps, 3)).toBe(false);
  });
});
