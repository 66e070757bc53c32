// What a hostile test of the loader broke (issue 11), driven as a user would: files that are
// UTF-16, hold a key twice, an id of 10 million characters or a name with a right-to-left
// override; a speed typed so small that the scene would last for years; and a page that must run
// under a Content-Security-Policy without inline styles. Each bad file is refused with its place
// and the open scene stays as it was.
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launch, type Browser } from './browser.ts';
import { button, expectNoErrors, field, openEditor, options, pickSceneFile, scene, typeValue } from './helpers.ts';

let b: Browser;
let errors: string[];

const obj = (id: string, name: string, x: number, speed = 2) => ({
  id, name, type: 'cube', interpolation: { path: 'linear', rotation: 'euler' },
  keyframes: [{ position: [x, 0, 0], speed }, { position: [x + 4, 0, 0], speed }],
});
const file = (objects: unknown[]) => JSON.stringify({ format: 'inbetween.scene', version: 1, fps: 30, objects });
const RLO_NAME = '\u202Egnp.exe';

beforeAll(async () => {
  b = await launch({ width: 1100, height: 700 });
  await b.context.addInitScript(() => {
    delete (window as { showSaveFilePicker?: unknown }).showSaveFilePicker;
    const w = window as unknown as { cspViolations: string[] };
    w.cspViolations = [];
    document.addEventListener('securitypolicyviolation', (e) => w.cspViolations.push(`${e.violatedDirective} ${e.blockedURI} ${e.sample}`));
  });
  b.page.on('dialog', (d) => void (d.type() === 'beforeunload' ? d.accept() : d.dismiss()));
  errors = await openEditor(b.page, inject('baseUrl'));
});
afterAll(async () => {
  await b?.close();
});

/** File ▸ Open… with these bytes, discarding unsaved changes when asked. */
async function openFile(p: Page, name: string, bytes: Buffer | string): Promise<void> {
  await pickSceneFile(p, { name, contents: bytes });
}

/** Opens a file that must be refused; returns the dialog's text and closes it. */
async function refusal(p: Page, name: string, bytes: Buffer | string): Promise<string> {
  await openFile(p, name, bytes);
  const dialog = p.getByRole('dialog', { name: `Could not open ${name}` });
  const text = (await dialog.locator('.message').textContent()) ?? '';
  await dialog.getByRole('button', { name: 'Close' }).click();
  return text;
}

async function openGood(p: Page): Promise<void> {
  await openFile(p, 'good.inbetween.json', file([obj('a', 'Alpha', 0), obj('b', 'Beta', 5)]));
  await p.waitForFunction(() => document.title === 'good.inbetween.json – Inbetween');
}

describe('hostile files', () => {
  it('a UTF-16 file is refused naming the encoding, like the command line does; UTF-8 with a byte order mark opens', async () => {
    const p = b.page;
    await openGood(p);
    const before = await scene(p);
    const text = file([obj('u', 'Unicode', 0)]);
    const utf16 = Buffer.concat([Buffer.from([0xff, 0xfe]), Buffer.from(text, 'utf16le')]);
    expect(await refusal(p, 'wide.inbetween.json', utf16))
      .toBe('(root): the file is UTF-16 (little-endian) text; scene files are UTF-8: save it as UTF-8 and open it again');
    expect(await scene(p)).toEqual(before);
    await openFile(p, 'bom.inbetween.json', Buffer.concat([Buffer.from([0xef, 0xbb, 0xbf]), Buffer.from(text)]));
    await p.waitForFunction(() => document.title === 'bom.inbetween.json – Inbetween');
    expect((await scene(p)).objects.map((o) => o.name)).toEqual(['Unicode']);
  });

  it('a key written twice is refused with its line, column and object; nothing of the file is loaded', async () => {
    const p = b.page;
    await openGood(p);
    const before = await scene(p);
    const twice = '{"format": "inbetween.scene", "version": 1,\n "objects": [' + JSON.stringify(obj('x', 'X', 0)).replace('"name":"X"', '"name":"X", "name":"Y"')
      + '],\n "objects": []}';
    expect(await refusal(p, 'twice.inbetween.json', twice)).toBe([
      'objects[0]: duplicate key "name" at line 2, column 36: a key may appear only once in an object',
      '(root): duplicate key "objects" at line 3, column 2: a key may appear only once in an object',
    ].join('\n'));
    expect(await scene(p)).toEqual(before);
  });

  it('an id of 10 million characters is refused at once with its place, and the scene stays', async () => {
    const p = b.page;
    await openGood(p);
    const before = await scene(p);
    const huge = file([obj('a', 'A', 0), obj('b', 'B', 1), obj('c', 'C', 2), { ...obj('x'.repeat(10_000_000), 'X', 3), name: undefined }]);
    expect(await refusal(p, 'long-id.inbetween.json', huge)).toBe('objects[3].id: must be a string of at most 200 characters (got 10000000 characters)');
    expect(await scene(p)).toEqual(before);
    // The editor still answers at once.
    await button(p, 'Add cube').click();
    await expect(options(p).count()).resolves.toBe(3);
  });

  it('a scene that would last about 1e9 s is refused when opened, with the numbers', async () => {
    const p = b.page;
    await openGood(p);
    const before = await scene(p);
    const slow = { ...obj('slow', 'Slow', 0, 1e-6), keyframes: [{ position: [0, 0, 0], speed: 1e-6 }, { position: [500, 0, 0], speed: 1e-6 }] };
    expect(await refusal(p, 'slow.inbetween.json', file([obj('a', 'A', 0), slow])))
      .toBe('objects[1]: lasts 5.0e8 s; a scene may last at most 86,400 s (24 h): give it higher speeds or shorter holds');
    expect(await scene(p)).toEqual(before);
  });

  it('typing a speed that would make the object last 4e6 s is refused beside the field, and nothing is stored', async () => {
    const p = b.page;
    await openGood(p);
    await options(p).filter({ hasText: 'Alpha' }).click();
    await typeValue(p, 'Keyframe number', '2');
    await typeValue(p, 'Speed', '0.000001'); // one slow key: the segment still takes 4 s
    expect((await scene(p)).objects[0]?.keyframes[1]?.speed).toBe(1e-6);
    await typeValue(p, 'Keyframe number', '1');
    await typeValue(p, 'Speed', '0.000001');
    const message = p.locator('.field', { has: field(p, 'Speed') }).locator('.field-error');
    await expect(message.textContent()).resolves.toBe('Alpha would last 4.0e6 s; a scene may last at most 86,400 s (24 h): give it higher speeds or shorter holds.');
    await expect(field(p, 'Speed').getAttribute('aria-invalid')).resolves.toBe('true');
    expect((await scene(p)).objects[0]?.keyframes[0]?.speed).toBe(2);
    await p.keyboard.press('Escape');
  });
});

describe('names shown as they are', () => {
  it('a right-to-left override in a name is shown as a mark: the row reads "⟨U+202E⟩gnp.exe", never "exe.png"', async () => {
    const p = b.page;
    await openFile(p, '\u202Enosj.neewtebni.evil', file([obj('spoof', RLO_NAME, 0), obj('b', 'Beta', 5)]));
    await p.waitForFunction(() => document.title.includes('nosj'));
    expect((await scene(p)).objects[0]?.name).toBe(RLO_NAME); // stored as it was
    const row = options(p).first();
    const name = row.locator('.object-name');
    await expect(name.textContent()).resolves.toBe('⟨U+202E⟩gnp.exe');
    await expect(name.evaluate((el) => el.tagName)).resolves.toBe('BDI');
    expect(await row.textContent()).not.toContain('\u202E');
    // As drawn: "g" comes before "e" from left to right (with the override it would be drawn last).
    const order = await name.evaluate((el) => {
      const text = el.firstChild!;
      const at = (i: number) => { const r = document.createRange(); r.setStart(text, i); r.setEnd(text, i + 1); return r.getBoundingClientRect().left; };
      const s = text.textContent!;
      return { g: at(s.indexOf('g')), x: at(s.indexOf('x')) };
    });
    expect(order.g).toBeLessThan(order.x);
    // The keyframe window names the selected object the same way; the title bar and the status show the file name's mark.
    await row.click();
    await expect(p.locator('.keyframe-object').textContent()).resolves.toBe('⟨U+202E⟩gnp.exe');
    expect(await p.evaluate(() => document.title)).toBe('⟨U+202E⟩nosj.neewtebni.evil – Inbetween');
    await expect(p.locator('#status').textContent()).resolves.toBe('Opened ⟨U+202E⟩nosj.neewtebni.evil');
    // The accessible name is the stored name, and renaming starts from it.
    await expect(p.getByRole('option', { name: RLO_NAME, exact: true }).count()).resolves.toBe(1);
    await p.keyboard.press('F2');
    const input = p.getByRole('textbox', { name: 'Object name' });
    await expect(input.inputValue()).resolves.toBe(RLO_NAME);
    await expect(input.getAttribute('dir')).resolves.toBe('auto');
    await p.keyboard.press('Escape');
  });

  it('control characters in a name show as their pictures', async () => {
    const p = b.page;
    await openFile(p, 'controls.inbetween.json', file([obj('c', 'tab\there\u0000\u200b', 0)]));
    await p.waitForFunction(() => document.title.startsWith('controls'));
    await expect(options(p).first().locator('.object-name').textContent()).resolves.toBe('tab␉here␀⟨U+200B⟩');
  });
});

describe('Content-Security-Policy without inline styles', () => {
  it('the page allows no inline style, and menus, dialogs, the export dialog and new objects cause no violation', async () => {
    const p = b.page;
    const csp = await p.evaluate(() => document.querySelector('meta[http-equiv="Content-Security-Policy"]')?.getAttribute('content') ?? '');
    expect(csp).toMatch(/style-src 'self'(;|$)/);
    expect(csp).not.toContain('unsafe-inline');
    // The style sheet is in force (the rows are laid out by it).
    await expect(options(p).first().evaluate((el) => getComputedStyle(el).position)).resolves.toBe('absolute');

    for (const menu of ['File', 'Edit', 'Object', 'View', 'Help']) {
      await p.getByRole('menuitem', { name: menu, exact: true }).click();
      await p.keyboard.press('Escape');
    }
    await p.getByRole('menuitem', { name: 'File', exact: true }).click();
    await p.getByRole('menuitem', { name: /^Export/ }).click();
    await p.getByRole('menuitem', { name: /^Video/ }).click();
    const video = p.getByRole('dialog', { name: 'Export video' });
    await video.getByLabel('Size').selectOption('custom');
    await video.getByRole('button', { name: 'Cancel' }).click();
    for (const [item, title] of [['User manual', 'User manual'], ['Keyboard shortcuts', 'Keyboard shortcuts'], ['About Inbetween', 'About Inbetween']] as const) {
      await p.getByRole('menuitem', { name: 'Help', exact: true }).click();
      await p.getByRole('menuitem', { name: new RegExp(`^${item}`) }).click();
      await p.getByRole('dialog', { name: title }).getByRole('button', { name: 'Close' }).click();
    }
    for (const kind of ['cube', 'sphere', 'cone']) await button(p, `Add ${kind}`).click();
    await options(p).last().click({ button: 'right' });
    await p.keyboard.press('Escape');
    await p.keyboard.press('F2');
    await p.keyboard.type(' renamed');
    await p.keyboard.press('Enter');
    await p.waitForTimeout(100); // a violation event is queued as a task
    expect(await p.evaluate(() => (window as unknown as { cspViolations: string[] }).cspViolations)).toEqual([]);
    expectNoErrors(errors);
  });
});
