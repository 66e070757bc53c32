// Never losing work: Save (a download here: the test browser's file pickers are switched off),
// Open by the picker and by dropping a file, the bad-file dialog, asking before unsaved work is
// dropped, autosave after a reload and after the page was closed, names as text, and the
// Content-Security-Policy. Then the limits: 100,000 objects open without a long task on the page
// (with progress and Cancel), a 70 MB file without models is refused with the 64 MB limit, a 450 MB one at once (400 MB with models); the main-thread cost of
// autosaving one edit at 10,000 objects and of restoring them.
import { mkdtempSync, readdirSync, readFileSync, rmSync, truncateSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { basename, join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { encodeBase64 } from '../src/core/model/base64.ts';
import { sha256Hex } from '../src/core/model/sha256.ts';
import { manyTriangles } from '../src/io/models/model-fixtures.ts';
import { launch, type Browser } from './browser.ts';
import { button, expectNoErrors, field, openEditor, options, pickSceneFile, recordLongTasks, scene, typeValue, type SceneJson } from './helpers.ts';

let b: Browser;
let errors: string[];
let alerts = 0;
/** Console errors the CSP test causes on purpose. */
const PROBES = /inline script violates|127\.0\.0\.2/;

const obj = (id: string, name: string, x: number) => ({
  id, name, type: 'cube', interpolation: { path: 'linear', rotation: 'euler' },
  keyframes: [{ position: [x, 0, 0], speed: 2 }, { position: [x + 4, 0, 0], speed: 2 }],
});
const file = (objects: unknown[]) => JSON.stringify({ format: 'inbetween.scene', version: 1, fps: 30, objects });

beforeAll(async () => {
  b = await launch({ width: 1100, height: 700 });
  await b.context.addInitScript(() => {
    // No native save picker in a headless test: Save falls back to a download.
    delete (window as { showSaveFilePicker?: unknown }).showSaveFilePicker;
    const w = window as unknown as { cspViolations: string[] };
    w.cspViolations = [];
    document.addEventListener('securitypolicyviolation', (e) => w.cspViolations.push(`${e.violatedDirective} ${e.blockedURI}`));
  });
  b.page.on('dialog', (d) => {
    if (d.type() === 'beforeunload') return void d.accept(); // leaving with unsaved work: the autosave has it
    alerts++;
    void d.dismiss();
  });
  errors = await openEditor(b.page, inject('baseUrl'));
});
afterAll(async () => {
  await b?.close();
});

const title = (p: Page) => p.evaluate(() => document.title);
const committed = (p: Page) => p.evaluate(() => window.inbetweenAutosave?.stats.committed ?? -1);
const violations = (p: Page) => p.evaluate(() => (window as unknown as { cspViolations: string[] }).cspViolations);

/**
 * Opens a file through File ▸ Open… and the picker, discarding unsaved changes when asked, on the
 * page in front (this file has two). (Ctrl+O is covered in e2e/editing.)
 */
async function openFile(p: Page, name: string, text: string): Promise<void> {
  await p.bringToFront();
  await pickSceneFile(p, { name, contents: text });
}

async function dropFile(p: Page, name: string, text: string): Promise<void> {
  await p.evaluate(([n, t]) => {
    const dt = new DataTransfer();
    dt.items.add(new File([t as string], n as string, { type: 'application/json' }));
    document.body.dispatchEvent(new DragEvent('dragover', { dataTransfer: dt, bubbles: true, cancelable: true }));
    document.body.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, [name, text]);
}

/** Answers the two-tab notice, where another page saved newer work, with "Keep mine as a new copy". */
async function keepMine(p: Page): Promise<void> {
  const keep = p.getByRole('alert', { name: 'Newer work in another tab.' }).getByRole('button', { name: 'Keep mine as a new copy' });
  if (await keep.count()) await keep.click();
}

/** Waits until the autosave has committed a save after `before`; returns how long it took. */
async function autosaved(p: Page, before: number): Promise<number> {
  const t0 = Date.now();
  await p.waitForFunction((n) => (window.inbetweenAutosave?.stats.committed ?? 0) > n, before);
  return Date.now() - t0;
}

describe('files', () => {
  it('runs under a Content-Security-Policy that forbids inline script, with no violation', async () => {
    const p = b.page;
    const csp = await p.evaluate(() => document.querySelector('meta[http-equiv="Content-Security-Policy"]')?.getAttribute('content') ?? '');
    // Scripts from this origin only; WebAssembly too (the bundled model decoders), but no eval.
    expect(csp).toMatch(/script-src 'self' 'wasm-unsafe-eval'(;|$)/);
    expect(csp).toContain("connect-src 'self'");
    expect(await violations(p)).toEqual([]);
    // An injected inline script does not run (the console errors these probes cause are ours, not the app's: see PROBES).
    const ran = await p.evaluate(async () => {
      const s = document.createElement('script');
      s.textContent = 'window.inlineRan = true';
      document.body.append(s);
      await new Promise((r) => setTimeout(r, 50));
      return (window as unknown as { inlineRan?: boolean }).inlineRan === true;
    });
    expect(ran).toBe(false);
    await p.waitForTimeout(50);
    // No eval, and nothing fetched from elsewhere (so a scene file cannot make the editor call out).
    expect(csp).not.toContain("'unsafe-eval'");
    const fetched = await p.evaluate(async () => {
      let fetched = false;
      try { await fetch('http://127.0.0.2:9/x'); fetched = true; } catch { /* refused */ }
      await new Promise((r) => setTimeout(r, 50));
      return fetched;
    });
    expect(fetched).toBe(false);
    const v = await violations(p);
    expect(v.some((x) => x.startsWith('connect-src') && x.includes('127.0.0.2'))).toBe(true);
    expect((await violations(p)).some((v) => v.startsWith('script-src'))).toBe(true);
  });

  it('the built app contains no eval and no new Function', () => {
    const dir = new URL('../dist/assets/', import.meta.url);
    const scripts = readdirSync(dir).filter((f) => f.endsWith('.js'));
    expect(scripts.length).toBeGreaterThan(0);
    for (const f of scripts) expect(readFileSync(new URL(f, dir), 'utf8')).not.toMatch(/\beval\(|new Function\(/);
  });

  it('Save downloads NAME.inbetween.json that reads back as the same scene; the title shows unsaved work', async () => {
    const p = b.page;
    expect(await title(p)).toBe('scene.inbetween.json – Inbetween');
    await p.getByRole('button', { name: 'Add cube' }).click();
    await typeValue(p, 'Position X', '3.25');
    expect(await title(p)).toBe('• scene.inbetween.json – Inbetween');
    const saved = await scene(p);
    const [download] = await Promise.all([p.waitForEvent('download'), p.keyboard.press('Control+s')]);
    expect(download.suggestedFilename()).toBe('scene.inbetween.json');
    const text = readFileSync(await download.path(), 'utf8');
    expect(JSON.parse(text)).toEqual(saved);
    await p.waitForFunction(() => !document.title.startsWith('•'));
    // …and it opens again as exactly that scene.
    await openFile(p, 'again.inbetween.json', text);
    await p.waitForFunction(() => document.title.startsWith('again.inbetween.json'));
    expect(await scene(p)).toEqual(saved);
  });

  it('the unsaved marker follows undo and redo: back at the saved state it goes, past it it stays', async () => {
    const p = b.page;
    const dirty = async () => (await title(p)).startsWith('• ');
    // The toolbar dims Undo and Redo when there is nothing to undo or redo (they stay focusable).
    const can = (name: 'Undo' | 'Redo') => button(p, name).evaluate((e) => !e.classList.contains('dim'));
    await p.getByRole('button', { name: 'Add sphere' }).click();
    expect(await dirty()).toBe(true);
    await Promise.all([p.waitForEvent('download'), p.keyboard.press('Control+s')]);
    await p.waitForFunction(() => !document.title.startsWith('•'));
    // edit, save, edit, undo: clean again
    await typeValue(p, 'Position X', '2.5');
    expect(await dirty()).toBe(true);
    await button(p, 'Undo').click();
    expect(await dirty()).toBe(false);
    // edit, save, undo: the saved sphere is gone, so it is unsaved; redo brings it back, clean
    await button(p, 'Undo').click();
    expect(await dirty()).toBe(true);
    await button(p, 'Redo').click();
    expect(await dirty()).toBe(false);
    // undo past the save and edit anew: the saved state can no longer be reached
    await button(p, 'Undo').click();
    await p.getByRole('button', { name: 'Add cone' }).click();
    expect(await dirty()).toBe(true);
    await button(p, 'Undo').click();
    expect(await dirty()).toBe(true);
    expect(await can('Undo')).toBe(false); // back at the opened file: nothing more to undo
    await button(p, 'Redo').click();
    expect(await dirty()).toBe(true);
    expect(await can('Redo')).toBe(false); // the saved sphere's redo step went with the new edit
  });

  it('a cancelled save picker (AbortError) writes nothing and shows no error; a refused one says so', async () => {
    // A fake File System Access picker: it answers as the next test step says.
    const p = await b.context.newPage();
    await p.addInitScript(() => {
      const w = window as unknown as { answer: string; written: string[]; showSaveFilePicker: unknown };
      w.answer = 'abort';
      w.written = [];
      w.showSaveFilePicker = () => {
        if (w.answer === 'abort') return Promise.reject(new DOMException('The user aborted a request.', 'AbortError'));
        if (w.answer === 'refuse') return Promise.reject(new DOMException('Not allowed here.', 'NotAllowedError'));
        return Promise.resolve({ name: 'kept.inbetween.json', createWritable: () => Promise.resolve({ write: async (t: Blob | string) => { w.written.push(typeof t === 'string' ? t : await t.text()); }, close: () => Promise.resolve() }) });
      };
    });
    await openEditor(p, inject('baseUrl'));
    await p.getByRole('button', { name: 'Add cube' }).click();
    const before = await title(p);
    expect(before.startsWith('• ')).toBe(true);
    await p.keyboard.press('Control+s');
    await p.waitForTimeout(300);
    expect(await title(p)).toBe(before);
    expect(await p.locator('dialog[open]').count()).toBe(0);
    expect(await p.evaluate(() => (window as unknown as { written: string[] }).written)).toEqual([]);
    await p.evaluate(() => { (window as unknown as { answer: string }).answer = 'refuse'; });
    await p.keyboard.press('Control+s');
    const failed = p.getByRole('dialog', { name: /^Could not save/ });
    await expect(failed.textContent()).resolves.toMatch(/NotAllowedError[\s\S]*autosave still has your work/);
    await failed.getByRole('button', { name: 'Close' }).click();
    expect(await title(p)).toBe(before);
    await p.evaluate(() => { (window as unknown as { answer: string }).answer = 'pick'; });
    await p.keyboard.press('Control+s');
    await p.waitForFunction(() => document.title === 'kept.inbetween.json – Inbetween');
    const written = await p.evaluate(() => (window as unknown as { written: string[] }).written);
    expect(written).toHaveLength(1);
    expect(JSON.parse(written[0] ?? '')).toEqual(await scene(p));
    await p.close();
  });

  it('where the browser can pick files, Save writes to the chosen file, again without asking; Save As asks', async () => {
    // A fake File System Access picker and handle (headless Chromium cannot show the real one):
    // createWritable() collects the bytes the editor writes.
    const p = await b.context.newPage();
    await p.addInitScript(() => {
      const w = window as unknown as { picks: string[]; written: Record<string, string>; showSaveFilePicker: unknown };
      w.picks = [];
      w.written = {};
      let n = 0;
      w.showSaveFilePicker = (o: { suggestedName: string }) => {
        const name = `picked-${++n}.inbetween.json`;
        w.picks.push(o.suggestedName);
        const createWritable = () => {
          let text = '';
          return Promise.resolve({ write: async (t: Blob | string) => { text += typeof t === 'string' ? t : await t.text(); }, close: () => { w.written[name] = text; return Promise.resolve(); } });
        };
        return Promise.resolve({ name, createWritable });
      };
    });
    await openEditor(p, inject('baseUrl'));
    const restoredName = (await title(p)).replace(/^• /, '').replace(' – Inbetween', ''); // the autosave's
    await p.getByRole('button', { name: 'Add cone' }).click();
    await p.keyboard.press('Control+s');
    await p.waitForFunction(() => document.title === 'picked-1.inbetween.json – Inbetween');
    await p.getByRole('button', { name: 'Add cube' }).click();
    expect(await title(p)).toBe('• picked-1.inbetween.json – Inbetween');
    await p.keyboard.press('Control+s');
    await p.waitForFunction(() => !document.title.startsWith('•'));
    await p.keyboard.press('Control+Shift+s');
    await p.waitForFunction(() => document.title.startsWith('picked-2'));
    const { picks, written } = await p.evaluate(() => {
      const w = window as unknown as { picks: string[]; written: Record<string, string> };
      return { picks: w.picks, written: w.written };
    });
    expect(picks).toEqual([restoredName, 'picked-1.inbetween.json']);
    expect(JSON.parse(written['picked-1.inbetween.json'] ?? '')).toEqual(await scene(p));
    expect(JSON.parse(written['picked-2.inbetween.json'] ?? '')).toEqual(await scene(p));
    await p.close();
  });

  it('Open reads a good file; a bad one shows every error with its place and keeps the scene', async () => {
    const p = b.page;
    await openFile(p, 'good.inbetween.json', file([obj('a', 'Alpha', 0), obj('b', 'Beta', 5)]));
    await p.waitForFunction(() => document.title === 'good.inbetween.json – Inbetween');
    expect((await scene(p)).objects.map((o) => o.name)).toEqual(['Alpha', 'Beta']);
    const before = await scene(p);

    const bad = file([{ id: 'a', type: 'pyramid', keyframes: [{ position: [0, 0, 0], speed: -2 }] }]);
    await openFile(p, 'bad.inbetween.json', bad);
    const dialog = p.getByRole('dialog', { name: 'Could not open bad.inbetween.json' });
    const text = await dialog.textContent();
    expect(text).toContain('objects[0].type: must be one of "cube", "sphere", "cone", "camera", "model" (got "pyramid")');
    expect(text).toContain('objects[0].keyframes[0].speed: must be a number from 0 to 1000 (got -2)');
    await dialog.getByRole('button', { name: 'Close' }).click();
    expect(await scene(p)).toEqual(before);

    await openFile(p, 'future.inbetween.json', JSON.stringify({ format: 'inbetween.scene', version: 99, objects: [] }));
    const future = p.getByRole('dialog', { name: 'Could not open future.inbetween.json' });
    await expect(future.textContent()).resolves.toMatch(/version 99 is newer than this editor reads \(2\)/);
    await future.getByRole('button', { name: 'Close' }).click();
    expect(await scene(p)).toEqual(before);
    expect(await title(p)).toBe('good.inbetween.json – Inbetween');
  });

  it('dropping a file onto the window opens it; a bad dropped file is refused the same way', async () => {
    const p = b.page;
    await dropFile(p, 'dropped.inbetween.json', file([obj('d', 'Dropped', 1)]));
    await p.waitForFunction(() => document.title.startsWith('dropped.inbetween.json'));
    expect((await scene(p)).objects.map((o) => o.id)).toEqual(['d']);
    const before = await scene(p);
    await dropFile(p, 'broken.json', '{"format": "inbetween.scene", "version": 1, "objects": [');
    const dialog = p.getByRole('dialog', { name: 'Could not open broken.json' });
    await expect(dialog.textContent()).resolves.toMatch(/line 1/);
    await dialog.getByRole('button', { name: 'Close' }).click();
    expect(await scene(p)).toEqual(before);
  });

  it('New and Open ask first when there are unsaved changes', async () => {
    const p = b.page;
    await p.getByRole('button', { name: 'Add sphere' }).click();
    const before = await scene(p);
    await p.getByRole('menuitem', { name: 'File' }).click();
    await p.getByRole('menuitem', { name: /^New/ }).click();
    const ask = p.getByRole('alertdialog', { name: 'Discard unsaved changes?' });
    await ask.getByRole('button', { name: 'Cancel' }).click();
    expect(await scene(p)).toEqual(before);
    // A dropped file asks too.
    await dropFile(p, 'other.inbetween.json', file([obj('o', 'Other', 0)]));
    await ask.getByRole('button', { name: 'Cancel' }).click();
    expect(await scene(p)).toEqual(before);
    await p.getByRole('menuitem', { name: 'File' }).click();
    await p.getByRole('menuitem', { name: /^New/ }).click();
    await ask.getByRole('button', { name: 'Discard changes' }).click();
    expect((await scene(p)).objects).toEqual([]);
    expect(await title(p)).toBe('scene.inbetween.json – Inbetween');
  });

  it('a name made of markup stays text and runs nothing', async () => {
    const p = b.page;
    const evil = '<img src=x onerror=alert(1)>';
    await openFile(p, 'evil.inbetween.json', file([obj('e', evil, 0)]));
    await p.waitForFunction(() => document.title.startsWith('evil.inbetween.json'));
    await expect(p.getByRole('option', { name: evil, exact: true }).count()).resolves.toBe(1);
    await p.waitForTimeout(200);
    expect(await p.evaluate(() => document.querySelectorAll('img').length)).toBe(0);
    expect(alerts).toBe(0);
  });

  it('autosave keeps every change within a second and brings it back on reload, unsaved marker included', async () => {
    const p = b.page;
    // The pages of the Save tests saved newer work meanwhile: this page was told (e2e/autosave) and keeps its own.
    await keepMine(p);
    const n = await committed(p);
    await typeValue(p, 'Position X', '7.5');
    const ms = await autosaved(p, n);
    expect(ms).toBeLessThan(1000);
    const edited = await scene(p);
    await p.reload();
    await p.waitForFunction(() => window.inbetween !== undefined);
    expect(await scene(p)).toEqual(edited);
    expect(await title(p)).toBe('• evil.inbetween.json – Inbetween');
    await expect(field(p, 'Position X').inputValue()).resolves.toBe('7.5');
  });

  it('a page closed without saving loses nothing: a new page shows the last state', async () => {
    const second = await b.context.newPage();
    await openEditor(second, inject('baseUrl'));
    expect(await scene(second)).toEqual(await scene(b.page));
    const n = await committed(second);
    await second.getByRole('button', { name: 'Add cone' }).click();
    await autosaved(second, n);
    const last = await scene(second);
    await second.close();
    const third = await b.context.newPage();
    await openEditor(third, inject('baseUrl'));
    expect(await scene(third)).toEqual(last);
    expect((await scene(third)).objects.map((o) => o.type)).toEqual(['cube', 'cone']);
    await third.close();
  });

  it('a restore that fails (storage refuses to read) never overwrites the autosave', async () => {
    const before = await b.context.newPage();
    await openEditor(before, inject('baseUrl'));
    const kept = await scene(before); // what the autosave holds now
    await before.close();
    const broken = await b.context.newPage();
    await broken.addInitScript(() => {
      IDBObjectStore.prototype.getAll = () => { throw new Error('reading blocked for the test'); };
    });
    await openEditor(broken, inject('baseUrl'));
    const dialog = broken.getByRole('dialog', { name: 'Autosave not restored' });
    await expect(dialog.textContent()).resolves.toMatch(/reading blocked for the test.*kept as it was/s);
    await dialog.getByRole('button').first().click();
    // Work on the start-up scene in that page is not written over the autosave.
    await broken.getByRole('button', { name: 'Add sphere' }).click();
    await broken.waitForTimeout(1200);
    await broken.close();
    const after = await b.context.newPage();
    await openEditor(after, inject('baseUrl'));
    expect(await scene(after)).toEqual(kept);
    await after.close();
  });

  it('with two tabs, the older one is told, and keeping its work it comes back whole', async () => {
    const p = b.page;
    await p.reload();
    await p.waitForFunction(() => window.inbetween !== undefined);
    const other = await b.context.newPage();
    await openEditor(other, inject('baseUrl'));
    const n = await committed(other);
    await other.getByRole('menuitem', { name: 'File' }).click();
    await other.getByRole('menuitem', { name: /^New/ }).click();
    await other.getByRole('alertdialog', { name: 'Discard unsaved changes?' }).getByRole('button', { name: 'Discard changes' }).click();
    await autosaved(other, n); // the store now holds an empty scene
    await other.close();
    const m = await committed(p);
    await p.getByRole('button', { name: 'Add sphere' }).click();
    await keepMine(p);
    await autosaved(p, m);
    const last = await scene(p);
    expect(last.objects.length).toBeGreaterThan(1);
    const third = await b.context.newPage();
    await openEditor(third, inject('baseUrl'));
    expect(await scene(third)).toEqual(last);
    await third.close();
  });

  it('a damaged autosave is not loaded: the editor starts afresh and says so', async () => {
    const p = b.page;
    await p.evaluate(() => new Promise<void>((resolve, reject) => {
      const req = indexedDB.open('inbetween-autosave');
      req.onsuccess = () => {
        const tx = req.result.transaction(['meta'], 'readwrite');
        tx.objectStore('meta').put({ format: 'inbetween.scene', version: 1, fps: 30, order: ['no-such-object'], fileName: 'x.inbetween.json', dirty: true }, 'header');
        tx.oncomplete = () => { req.result.close(); resolve(); };
        tx.onerror = () => reject(tx.error ?? new Error('the transaction failed'));
      };
      req.onerror = () => reject(req.error ?? new Error('the database did not open'));
    }));
    await p.reload();
    await p.waitForFunction(() => window.inbetween !== undefined);
    await expect(p.locator('#status').textContent()).resolves.toMatch(/autosaved scene could not be read/);
    expect((await scene(p)).objects.map((o) => o.type)).toEqual(['cube', 'sphere', 'cone']);
    expect(await title(p)).toBe('scene.inbetween.json – Inbetween');
  });

  describe('a 100,000-object file', () => {
    // Drawn by SwiftShader, one frame of 100,000 objects occupies this machine's two cores for
    // 7–55 s and blocks the page (software compositing reads the frame back), whatever the loading
    // does. So these pages run with ?bench, where the editor draws no frames (and keeps no
    // autosave): what is measured is the opening alone. 2 keys per object: a 30 MB file.
    let big: Page;
    const dir = mkdtempSync(join(tmpdir(), 'inbetween-e2e-files-'));
    const path = join(dir, 'big.inbetween.json');
    const tasks = (p: Page, from: string, to?: string) => p.evaluate(([a, z]) => {
      const mark = (name: string) => performance.getEntriesByName(name).at(-1)?.startTime;
      const start = mark(a) ?? 0, end = z ? mark(z) ?? Infinity : Infinity;
      return (window as unknown as { longTasks: { start: number; ms: number }[] }).longTasks
        .filter((t) => t.start >= start && t.start <= end).map((t) => Math.round(t.ms));
    }, [from, to] as const);
    const pickBig = async () => {
      await big.bringToFront();
      await pickSceneFile(big, path);
    };

    beforeAll(async () => {
      writeFileSync(path, file(Array.from({ length: 100_000 }, (_, i) => obj(`o${i}`, `Object ${i}`, i % 100))));
      big = await b.context.newPage();
      await recordLongTasks(big);
      await openEditor(big, `${inject('baseUrl')}?bench`);
    });
    afterAll(async () => {
      await big?.close();
      rmSync(dir, { recursive: true, force: true });
    });

    it('Cancel during the load keeps the open scene as it was', async () => {
      const before = await scene(big);
      const name = await title(big);
      await pickBig();
      const progress = big.getByRole('dialog', { name: 'Opening big.inbetween.json' });
      await progress.getByRole('button', { name: 'Cancel' }).click();
      await expect(progress.count()).resolves.toBe(0);
      await expect(big.locator('#status').textContent()).resolves.toMatch(/cancelled; the scene is as it was/);
      await big.waitForTimeout(1000); // nothing arrives later
      expect(await title(big)).toBe(name);
      expect(await scene(big)).toEqual(before);
    });

    it('opens with a progress indication and no main-thread task over 400 ms; the scene arrives whole', async () => {
      const t0 = Date.now();
      await pickBig();
      const progress = big.getByRole('dialog', { name: 'Opening big.inbetween.json' });
      await expect(progress.locator('.progress-text').textContent()).resolves.toMatch(/^Opening big\.inbetween\.json… \d+ %$/);
      await big.waitForFunction(() => document.title === 'big.inbetween.json – Inbetween', undefined, { timeout: 60_000 });
      const wall = Date.now() - t0;
      const long = await tasks(big, 'inbetween:open-start', 'inbetween:opened');
      console.log(`open 100,000 objects (2 keys, 30 MB): ${wall} ms; main-thread tasks over 50 ms: ${JSON.stringify(long)}`);
      // The loading runs in a worker and hands over chunks of a few milliseconds; the longest task
      // is the swap at the end, where editor, view and panels take the new scene at once (measured
      // 130–160 ms here, a garbage collection of up to ~70 ms included). 400 ms leaves room for a
      // busy machine; work that moved back onto the page would exceed it many times over (checking
      // the file takes ~0.8 s here, preparing the motion ~3 s).
      expect(Math.max(0, ...long)).toBeLessThan(400);
      expect(await big.evaluate(() => (window.inbetween.getScene() as unknown as SceneJson).objects.length)).toBe(100_000);
      expect(await big.evaluate(() => window.inbetween.getState())).toBe('stopped');
    });

    it('resizing the window of a page that does not draw draws nothing (no frame of 100,000 objects holds the page)', async () => {
      const from = await big.evaluate(() => performance.now());
      const size = big.viewportSize() ?? { width: 1280, height: 720 };
      await big.setViewportSize({ width: size.width - 40, height: size.height - 30 });
      await big.waitForTimeout(1500);
      await big.setViewportSize(size);
      await big.waitForTimeout(1500);
      const long = await big.evaluate((t) => (window as unknown as { longTasks: { start: number; ms: number }[] }).longTasks
        .filter((x) => x.start >= t).map((x) => Math.round(x.ms)), from);
      // One SwiftShader frame of this scene holds the page for seconds; without a draw the resize is
      // a layout pass of a few milliseconds.
      expect(Math.max(0, ...long)).toBeLessThan(400);
    });

    it('Save writes the 100,000 objects in a worker: no long task on the page, and the file reads back', async () => {
      await big.bringToFront();
      const from = await big.evaluate(() => performance.now());
      const t0 = Date.now();
      const [download] = await Promise.all([big.waitForEvent('download', { timeout: 60_000 }), big.keyboard.press('Control+s')]);
      const wall = Date.now() - t0;
      const long = await big.evaluate((t) => (window as unknown as { longTasks: { start: number; ms: number }[] }).longTasks
        .filter((x) => x.start >= t).map((x) => Math.round(x.ms)), from);
      console.log(`save 100,000 objects: ${wall} ms; main-thread tasks over 50 ms: ${JSON.stringify(long)}`);
      expect(Math.max(0, ...long)).toBeLessThan(400);
      const saved = JSON.parse(readFileSync(await download.path(), 'utf8')) as SceneJson;
      expect(saved.objects).toHaveLength(100_000);
      expect(saved.objects[99_999]).toMatchObject({ id: 'o99999', name: 'Object 99999', keyframes: [{ position: [99, 0, 0] }, { position: [103, 0, 0] }] });
    });

    it('a 70 MB file without models is refused with the 64 MB limit, a 450 MB file at once with the 400 MB one; the scene stays', async () => {
      const huge = join(dir, 'huge.inbetween.json');
      const head = '{"format":"inbetween.scene","version":1,"objects":[],"pad":"', tail = '"}';
      writeFileSync(huge, `${head}${'x'.repeat(70 * 2 ** 20 - head.length - tail.length)}${tail}`);
      const sparse = join(dir, 'sparse.inbetween.json');
      writeFileSync(sparse, '');
      truncateSync(sparse, 450 * 2 ** 20);
      try {
        const before = await title(big);
        await big.bringToFront();
        for (const [file, message] of [
          [huge, '(root): the file is too large: more than 64 MB (the limit for a scene file)'],
          [sparse, '(root): the file is too large: 450 MB, more than the 400 MB a scene file with models may have (64 MB without them)'],
        ] as const) {
          const chooser = big.waitForEvent('filechooser');
          await big.getByRole('menuitem', { name: 'File' }).click();
          await big.getByRole('menuitem', { name: /^Open/ }).click();
          const t0 = Date.now();
          await (await chooser).setFiles(file);
          const dialog = big.getByRole('dialog', { name: `Could not open ${basename(file)}` });
          await expect(dialog.textContent()).resolves.toContain(message);
          console.log(`${basename(file)} refused after ${Date.now() - t0} ms`);
          await dialog.getByRole('button', { name: 'Close' }).click();
          expect(await title(big)).toBe(before);
        }
      } finally {
        rmSync(huge, { force: true });
        rmSync(sparse, { force: true });
      }
    });

    it('a 100,000-object file with bad objects deep inside (checked in the loading workers) is refused with every error and its place; the scene stays', async () => {
      const bad = join(dir, 'bad-deep.inbetween.json');
      const objects: Record<string, unknown>[] = Array.from({ length: 100_000 }, (_, i) => obj(`o${i}`, `Object ${i}`, i % 100));
      (objects[54_321]!['keyframes'] as Record<string, unknown>[])[1]!['speed'] = -2;
      objects[99_999]!['id'] = 'o7';
      writeFileSync(bad, file(objects));
      try {
        const before = await title(big);
        const count = await big.evaluate(() => (window.inbetween.getScene() as unknown as SceneJson).objects.length);
        await big.bringToFront();
        const chooser = big.waitForEvent('filechooser');
        await big.getByRole('menuitem', { name: 'File' }).click();
        await big.getByRole('menuitem', { name: /^Open/ }).click();
        await (await chooser).setFiles(bad);
        const dialog = big.getByRole('dialog', { name: 'Could not open bad-deep.inbetween.json' });
        await dialog.waitFor({ timeout: 120_000 });
        const text = await dialog.textContent();
        expect(text).toContain('objects[54321].keyframes[1].speed: must be a number from 0 to 1000 (got -2)');
        expect(text).toContain('objects[99999].id: "o7" is already the id of objects[7]');
        await dialog.getByRole('button', { name: 'Close' }).click();
        expect(await title(big)).toBe(before);
        expect(await big.evaluate(() => (window.inbetween.getScene() as unknown as SceneJson).objects.length)).toBe(count);
      } finally {
        rmSync(bad, { force: true });
      }
    });
  });

  it('autosaving one edit at 10,000 objects costs the main thread at most 16 ms, also with a 20 MB model in the scene', async () => {
    const p = b.page;
    await p.reload(); // the state the other pages left
    await p.waitForFunction(() => window.inbetween !== undefined);
    const objects = Array.from({ length: 10_000 }, (_, i) => obj(`o${i}`, `Object ${i}`, i % 100));
    // A real GLB of 20.6 MB (1.8 million triangles) kept as the scene's asset: no object shows it
    // (drawing 1.8 million triangles is not what is measured here), but the autosave must carry it.
    const glb = await manyTriangles(1_800_000, 1);
    expect(glb.byteLength).toBeGreaterThan(20 * 2 ** 20);
    const hash = sha256Hex(glb);
    const withModel = JSON.stringify({ format: 'inbetween.scene', version: 2, fps: 30, objects,
      assets: [{ id: 'big', name: 'Big.glb', hash, bytes: encodeBase64(glb) }] });
    const n0 = await committed(p);
    await openFile(p, 'big.inbetween.json', withModel);
    await p.waitForFunction(() => (window.inbetween.getScene() as unknown as SceneJson).objects.length === 10_000, undefined, { timeout: 60_000 });
    await autosaved(p, n0);
    await options(p).first().click();
    const costs: number[] = [];
    for (let i = 0; i < 8; i++) {
      const n = await committed(p);
      await typeValue(p, 'Position X', String(10 + i));
      await autosaved(p, n);
      const s = await p.evaluate(() => window.inbetweenAutosave!.stats);
      expect(s.lastWritten).toBe(1);
      expect(s.lastDeleted).toBe(0);
      expect(s.lastAssetsWritten).toBe(0); // an edit never rewrites the model's bytes
      costs.push(s.lastCostMs);
    }
    costs.sort((x, y) => x - y);
    console.log(`autosave main-thread cost per edit at 10,000 objects with a ${(glb.byteLength / 2 ** 20).toFixed(1)} MB model: median ${costs[4]?.toFixed(2)} ms, max ${costs[7]?.toFixed(2)} ms`);
    // The median, not the worst: one edit of eight may meet a GC pause or a busy core. Writing
    // every record instead of the changed one (10,000 structured clones per edit) is the regression
    // this bound is meant to catch.
    expect(costs[4]).toBeLessThanOrEqual(16);
    // and it comes back after a reload, restored in the loading worker: no long task on the page
    await recordLongTasks(p);
    await p.reload();
    await p.waitForFunction(() => window.inbetween !== undefined, undefined, { timeout: 60_000 });
    const restoring = await p.evaluate(() => {
      const at = (name: string) => performance.getEntriesByName(name).at(-1)?.startTime ?? NaN;
      const start = at('inbetween:restore-start'), end = at('inbetween:restored');
      const long = (window as unknown as { longTasks: { start: number; ms: number }[] }).longTasks
        .filter((t) => t.start >= start && t.start <= end).map((t) => Math.round(t.ms));
      return { ms: end - start, long };
    });
    console.log(`restore of 10,000 objects: ${restoring.ms.toFixed(0)} ms; main-thread tasks over 50 ms meanwhile: ${JSON.stringify(restoring.long)}`);
    expect(Math.max(0, ...restoring.long)).toBeLessThan(250);
    const back = await p.evaluate(() => {
      const s = window.inbetween.getScene() as unknown as SceneJson & { assets?: { id: string; hash: string; bytes: string }[] };
      return { count: s.objects.length, x: s.objects[0]?.keyframes[0]?.position[0], assets: s.assets?.map((a) => ({ id: a.id, hash: a.hash, length: a.bytes.length })) };
    });
    expect(back.count).toBe(10_000);
    expect(back.x).toBe(17);
    // the model came back from the autosave, bytes and all (its hash was checked on the way in)
    expect(back.assets).toEqual([{ id: 'big', hash, length: encodeBase64(glb).length }]);
    expectNoErrors(errors.filter((e) => !PROBES.test(e)));
    expect(alerts).toBe(0);
  });
});
