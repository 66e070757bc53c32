// Autosave against the hostile cases: the browser killed (SIGKILL, no unload) in the middle of a
// stream of edits, storage that refuses to write or to open, and two tabs that both edit.
// AUTOSAVE_KILL_RUNS=20 runs the kill test 20 times and prints the loss per run.
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, describe, expect, inject, it } from 'vitest';
import { launch, launchKillable, type Browser } from './browser.ts';
import { button, expectNoErrors, field, openEditor, scene, typeValue } from './helpers.ts';

const committed = (p: Page) => p.evaluate(() => window.inbetweenAutosave?.stats.committed ?? -1);

/** Waits until the autosave has committed a save after `before`. */
async function autosaved(p: Page, before: number): Promise<void> {
  await p.waitForFunction((n) => (window.inbetweenAutosave?.stats.committed ?? -1) > n, before, { timeout: 30_000 });
}

/** Every keyframe's x in the scene, the values the edit stream typed among them. */
async function xs(p: Page): Promise<number[]> {
  return (await scene(p)).objects.flatMap((o) => o.keyframes.map((k) => k.position[0] ?? Number.NaN));
}

/** The edits are one every EDIT_MS; the value of edit i is BASE + i, so the survivor names itself. */
const EDIT_MS = 200;
const BASE = 500;
/**
 * What a kill may take, counted from the last edit that survived to the last edit made: a save
 * starts at most 400 ms (MAX_WAIT_MS) after the first change it holds, the edit before that change
 * survived (up to one edit interval, 200 ms, earlier), and the save then needs its write time to
 * commit (IndexedDB keeps what has committed). 400 + 200 leaves 400 ms for the write and for edits that come slower than planned on a loaded machine.
 */
const MAX_LOSS_S = 1.0;
const RUNS = Number(process.env['AUTOSAVE_KILL_RUNS'] ?? 5);

interface KillRun { run: number; killAfterS: number; made: number; survived: number; lostS: number }
const runs: KillRun[] = [];

describe('autosave under a hard kill', () => {
  afterAll(() => {
    console.log(`autosave kill test, ${EDIT_MS} ms between edits:\nrun | killed after | edits made | survived | edits lost | seconds lost\n${
      runs.map((r) => `${r.run} | ${r.killAfterS.toFixed(2)} s | ${r.made} | ${r.survived} | ${r.made - r.survived} | ${r.lostS.toFixed(3)}`).join('\n')}`);
  });

  for (let run = 1; run <= RUNS; run++) {
    it(`run ${run}: SIGKILL at a random point of a stream of edits loses at most ${MAX_LOSS_S} s of them`, async () => {
      const dir = mkdtempSync(join(tmpdir(), 'inbetween-kill-'));
      try {
        const first = await launchKillable(dir);
        const p = first.page;
        await openEditor(p, inject('baseUrl'));
        const n0 = await committed(p);
        await autosaved(p, n0 - 1); // the start-up scene is stored: the baseline
        await expect(field(p, 'Position X').isEnabled()).resolves.toBe(true);
        const before = await xs(p);
        expect(before.some((x) => x >= BASE)).toBe(false);

        // Edit i happens between start[i] and end[i] (wall clock, shared with the next browser).
        const start: number[] = [], end: number[] = [];
        const killAfter = 1500 + Math.random() * 3000;
        const t0 = Date.now();
        let killedAt = 0;
        const killer = new Promise<void>((resolve) => setTimeout(() => {
          killedAt = Date.now();
          void first.kill().then(resolve);
        }, killAfter));
        for (let i = 1; !killedAt; i++) {
          const due = t0 + (i - 1) * EDIT_MS;
          if (due > Date.now()) await new Promise((r) => setTimeout(r, due - Date.now()));
          if (killedAt) break;
          start[i] = Date.now();
          try {
            await typeValue(p, 'Position X', String(BASE + i));
          } catch {
            break; // the browser died under this edit
          }
          if (!killedAt) end[i] = Date.now();
        }
        await killer;

        const second = await launchKillable(dir);
        try {
          const q = second.page;
          await openEditor(q, inject('baseUrl'));
          const edited = (await xs(q)).filter((x) => x >= BASE);
          const survived = edited.length ? Math.max(...edited) - BASE : 0;
          const made = end.length - 1; // edits that completed before the kill
          const inFlight = start.length > end.length; // one was under way when the browser died
          // The last edit made: the one under way counts as made at the kill, if it survived.
          const lastMade = survived > made ? killedAt : (end[made] ?? t0);
          const lastSurvived = survived > 0 ? (start[survived] ?? t0) : t0;
          const lostS = Math.max(0, lastMade - lastSurvived) / 1000;
          runs.push({ run, killAfterS: (killedAt - t0) / 1000, made: Math.max(made, survived), survived, lostS });
          expect(made, 'edits made before the kill').toBeGreaterThan(4);
          expect(survived).toBeLessThanOrEqual(made + (inFlight ? 1 : 0));
          expect(lostS, `${made} edits made, ${survived} survived`).toBeLessThanOrEqual(MAX_LOSS_S);
        } finally {
          await second.kill();
        }
      } finally {
        rmSync(dir, { recursive: true, force: true });
      }
    }, 120_000);
  }
});

describe('autosave that cannot write', () => {
  let b: Browser | undefined;
  afterAll(async () => { await b?.close(); });

  it('a refused write shows a persistent warning with Save, keeps retrying, and goes away once a write lands', async () => {
    b = await launch({ width: 1100, height: 700 });
    await b.context.addInitScript(() => {
      delete (window as { showSaveFilePicker?: unknown }).showSaveFilePicker; // Save falls back to a download
      const w = window as unknown as { refuseWrites: boolean };
      w.refuseWrites = false;
      // eslint-disable-next-line @typescript-eslint/unbound-method -- the patch below calls it back with apply(this)
      const put = IDBObjectStore.prototype.put;
      IDBObjectStore.prototype.put = function (this: IDBObjectStore, ...args: Parameters<IDBObjectStore['put']>) {
        if (w.refuseWrites) throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
        return put.apply(this, args);
      };
    });
    const p = b.page;
    const errors = await openEditor(p, inject('baseUrl'));
    await autosaved(p, (await committed(p)) - 1);
    await p.evaluate(() => { (window as unknown as { refuseWrites: boolean }).refuseWrites = true; });
    await typeValue(p, 'Position X', '4.5');
    const warning = p.getByRole('alert', { name: 'Autosave failed.' });
    await warning.waitFor();
    await expect(warning.textContent()).resolves.toContain('Changes are not being saved automatically: the browser\'s storage is full. Save to a file to keep them.');
    // It stays while writes keep failing (retries 1 s, 2 s … apart), and more edits do not lose it.
    await typeValue(p, 'Position X', '5.5');
    await p.waitForTimeout(2500);
    await expect(warning.isVisible()).resolves.toBe(true);
    expect(await p.evaluate(() => window.inbetweenAutosave?.stats.failed ?? 0)).toBeGreaterThanOrEqual(2);
    // Save in it is a button the keyboard reaches; it writes the file.
    const save = warning.getByRole('button', { name: 'Save' });
    await save.focus();
    const download = p.waitForEvent('download');
    await p.keyboard.press('Enter');
    const text = await (await download).createReadStream().then(async (s) => {
      const chunks: Buffer[] = [];
      for await (const c of s) chunks.push(c as Buffer);
      return Buffer.concat(chunks).toString('utf8');
    });
    expect(text).toContain('5.5');
    // Storage works again: the next retry lands, the warning goes, and a reload has the last edit.
    const n = await committed(p);
    await p.evaluate(() => { (window as unknown as { refuseWrites: boolean }).refuseWrites = false; });
    await autosaved(p, n);
    await warning.waitFor({ state: 'detached' });
    await p.reload();
    await p.waitForFunction(() => window.inbetween !== undefined);
    expect(await xs(p)).toContain(5.5);
    expectNoErrors(errors);
  });

  it('Save to a file that fails while writing says so and discards the half-written copy', async () => {
    const c = await launch({ width: 1100, height: 700 });
    try {
      await c.context.addInitScript(() => {
        const w = window as unknown as { aborted: string[]; showSaveFilePicker: unknown };
        w.aborted = [];
        w.showSaveFilePicker = () => Promise.resolve({
          name: 'full-disk.inbetween.json',
          createWritable: () => Promise.resolve({
            write: () => Promise.reject(new DOMException('The disk is full.', 'QuotaExceededError')),
            close: () => Promise.reject(new Error('closed after a failed write')),
            abort: (why: unknown) => { w.aborted.push(String((why as Error).name)); return Promise.resolve(); },
          }),
        });
      });
      await openEditor(c.page, inject('baseUrl'));
      await c.page.getByRole('button', { name: 'Add cube' }).click();
      await c.page.keyboard.press('Control+s');
      const failed = c.page.getByRole('dialog', { name: /^Could not save/ });
      await expect(failed.textContent()).resolves.toMatch(/QuotaExceededError: The disk is full/);
      expect(await c.page.evaluate(() => (window as unknown as { aborted: string[] }).aborted)).toEqual(['QuotaExceededError']);
      expect(await c.page.evaluate(() => document.title)).toMatch(/^• /); // still unsaved
    } finally {
      await c.close();
    }
  });

  it('storage that does not open at all (private mode) is said once: autosave is off', async () => {
    const c = await launch({ width: 1100, height: 700 });
    try {
      await c.context.addInitScript(() => {
        IDBFactory.prototype.open = () => { throw new DOMException('The user denied permission to access the database.', 'SecurityError'); };
      });
      await openEditor(c.page, inject('baseUrl'));
      const off = c.page.getByRole('alert', { name: 'Autosave is off.' });
      await expect(off.textContent()).resolves.toContain('Changes are not being saved automatically: the browser does not allow this page to store data (private browsing, or site data switched off). Save to a file to keep them.');
      await expect(off.getByRole('button', { name: 'Save' }).isEnabled()).resolves.toBe(true);
      await c.page.getByRole('button', { name: 'Add sphere' }).click();
      await expect(c.page.getByRole('alert').count()).resolves.toBe(1);
    } finally {
      await c.close();
    }
  });
});

describe('two tabs on one autosave', () => {
  let b: Browser | undefined;
  afterAll(async () => { await b?.close(); });

  const conflict = (p: Page) => p.getByRole('alert', { name: 'Newer work in another tab.' });
  const copyNotice = (p: Page) => p.getByRole('alert', { name: 'Another autosaved copy exists.' });
  const objectTypes = async (p: Page) => (await scene(p)).objects.map((o) => o.type);
  /** What the autosave holds: a fresh tab's restore (a tab that only restores writes nothing). */
  async function stored(): Promise<{ xs: number[]; types: string[] }> {
    const c = await b!.context.newPage();
    await openEditor(c, inject('baseUrl'));
    const r = { xs: await xs(c), types: await objectTypes(c) };
    await c.close();
    return r;
  }

  it('the older tab is told, writes nothing over the newer work, and either choice keeps both', async () => {
    b = await launch({ width: 1100, height: 700 });
    b.context.on('page', (pg) => pg.on('dialog', (d) => void d.accept()));
    const a = b.page;
    a.on('dialog', (d) => void d.accept());
    await openEditor(a, inject('baseUrl'));
    await autosaved(a, (await committed(a)) - 1);
    const tabB = await b.context.newPage();
    await openEditor(tabB, inject('baseUrl'));

    // A edits and saves; B holds the older copy and edits too.
    const n = await committed(a);
    await typeValue(a, 'Position X', '11');
    await autosaved(a, n);
    await conflict(tabB).waitFor();
    const bSaves = await committed(tabB);
    const count = (await objectTypes(a)).length;
    await button(tabB, 'Add sphere').click();
    await tabB.waitForTimeout(1500);
    expect(await committed(tabB)).toBe(bSaves);
    const afterB = await stored();
    expect(afterB.xs).toContain(11);
    expect(afterB.types).toHaveLength(count);
    expect(await objectTypes(tabB)).toHaveLength(count + 1); // B's edit is still there, pending

    // "Keep mine as a new copy": B's work becomes the autosave, A's is kept aside; A is told.
    await conflict(tabB).getByRole('button', { name: 'Keep mine as a new copy' }).click();
    await autosaved(tabB, bSaves);
    await conflict(tabB).waitFor({ state: 'detached' });
    await conflict(a).waitFor();
    const reloaded = await b.context.newPage();
    await openEditor(reloaded, inject('baseUrl'));
    expect(await objectTypes(reloaded)).toHaveLength(count + 1);
    expect(await xs(reloaded)).not.toContain(11);
    // On reload the copy is offered; opening it brings A's work back, and B's is kept in its place.
    const notice = copyNotice(reloaded);
    await expect(notice.textContent()).resolves.toMatch(/Work from another tab was kept aside/);
    const r0 = await committed(reloaded);
    await notice.getByRole('button', { name: 'Open the copy' }).click();
    await autosaved(reloaded, r0);
    expect(await xs(reloaded)).toContain(11);
    expect(await objectTypes(reloaded)).toHaveLength(count);
    await reloaded.close();
    const third = await b.context.newPage();
    await openEditor(third, inject('baseUrl'));
    expect(await xs(third)).toContain(11);
    await copyNotice(third).waitFor(); // B's work, kept aside
    await third.close();

    // "Reload their work" in A (told when B kept its own): A shows what the autosave holds now.
    await conflict(a).getByRole('button', { name: 'Reload their work' }).click();
    await conflict(a).waitFor({ state: 'detached' });
    // The notice goes at once; the restore that follows replaces the scene a moment later, so
    // wait for it before editing (an edit typed before it lands is replaced by the restored scene).
    await expect.poll(() => a.locator('#status').textContent()).toBe('Reloaded the work of the other tab');
    expect(await xs(a)).toContain(11);
    // And from then on A saves on top of it, no longer in conflict.
    const m = await committed(a);
    await typeValue(a, 'Position X', '12');
    await autosaved(a, m);
    expect((await stored()).xs).toContain(12);
    await tabB.close();
  });
});
