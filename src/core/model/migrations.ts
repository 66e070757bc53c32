// Versioned migrations as an ordered list of small `up` steps (the tldraw way): a file of version
// N is lifted by the step `from: N`, then N + 1, … until CURRENT_VERSION. Steps see raw JSON (the
// file before validation) and must return a new object rather than change their argument.
import { SceneError, describeValue } from './errors.ts';
import { CURRENT_VERSION } from './types.ts';

export type JsonObject = Record<string, unknown>;

export interface Migration {
  /** The version this step reads; it produces `from + 1`. */
  readonly from: number;
  readonly description: string;
  /**
   * The step only adds optional fields, so the older file means exactly what it meant before and
   * reading it is not worth a warning (`inbetween validate` would otherwise warn on every such file).
   */
  readonly quiet?: boolean;
  /**
   * The step leaves the objects as they are: a big file's loading workers may then check its
   * objects as written (io/load-pipeline.ts parses them a chunk at a time, apart from the rest).
   */
  readonly keepsObjects?: boolean;
  up(json: JsonObject): JsonObject;
}

/** Append steps; never reorder. */
export const MIGRATIONS: readonly Migration[] = [
  {
    from: 1,
    // Version 2 (SPEC §7) only adds fields, each optional or with a default that is version 1's
    // behaviour: per key `scale` (1) and `color` (the type's), the scene's `background` and
    // `exportHelpers`. A version-1 file therefore reads unchanged.
    description: 'version 2 adds optional fields; nothing changes',
    quiet: true,
    keepsObjects: true,
    up: (json) => ({ ...json }),
  },
];

export type MigrateResult =
  | { readonly ok: true; readonly json: JsonObject; readonly from: number }
  | { readonly ok: false; readonly error: SceneError };

const versionError = (message: string): MigrateResult => ({ ok: false, error: new SceneError('version', message) });

/** Brings `json` from its own version to `target`, or says why it cannot. Never throws. */
export function migrate(
  json: JsonObject,
  steps: readonly Migration[] = MIGRATIONS,
  target: number = CURRENT_VERSION,
): MigrateResult {
  const from = json['version'];
  if (from === undefined) {
    return versionError(`is missing (must be an integer; this editor reads version ${target})`);
  }
  if (typeof from !== 'number' || !Number.isInteger(from)) {
    return versionError(`must be an integer (got ${describeValue(from)})`);
  }
  if (from > target) {
    return versionError(`version ${from} is newer than this editor reads (${target}); update Inbetween`);
  }
  let out = json;
  for (let v = from; v < target; v++) {
    const step = steps.find((s) => s.from === v);
    if (step === undefined) {
      return versionError(
        `version ${from} is older than this editor reads (${target}) and cannot be migrated: there is no migration from version ${v}`,
      );
    }
    let next: unknown;
    try {
      next = step.up(out);
    } catch (e) {
      const why = e instanceof Error ? e.message : String(e);
      return versionError(`could not migrate from version ${v} to ${v + 1} (${step.description}): ${why}`);
    }
    if (typeof next !== 'object' || next === null || Array.isArray(next)) {
      return versionError(`the migration from version ${v} (${step.description}) did not give an object`);
    }
    out = { ...(next as JsonObject), version: v + 1 };
  }
  return { ok: true, json: out, from };
}

/** Checks a step list: unique `from`, consecutive, all below `target`. Empty means fine. */
export function checkMigrations(steps: readonly Migration[], target: number = CURRENT_VERSION): string[] {
  const problems: string[] = [];
  const froms = steps.map((s) => s.from);
  froms.forEach((f, i) => {
    if (!Number.isInteger(f)) problems.push(`step ${i}: from ${f} is not an integer`);
    if (f >= target) problems.push(`step ${i}: from ${f} is not below the current version ${target}`);
    if (froms.indexOf(f) !== i) problems.push(`step ${i}: a second step from version ${f}`);
    if (i > 0 && f !== (froms[i - 1] ?? 0) + 1) problems.push(`step ${i}: from ${f} does not follow ${froms[i - 1]}`);
  });
  if (froms.length > 0 && froms[froms.length - 1] !== target - 1) {
    problems.push(`the last step must lead to version ${target}`);
  }
  return problems;
}

/**
 * Whether the objects of a file of this `version` need no migration: it is the current version,
 * or every step from it on keeps the objects. False for a version no step reads (the whole check
 * then says why).
 */
export function objectsNeedNoMigration(version: unknown, steps: readonly Migration[] = MIGRATIONS, target: number = CURRENT_VERSION): boolean {
  if (typeof version !== 'number' || !Number.isInteger(version) || version > target) return false;
  for (let v = version; v < target; v++) if (steps.find((s) => s.from === v)?.keepsObjects !== true) return false;
  return true;
}
