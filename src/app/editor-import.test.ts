// Editor.importModel through TestEditor: the model object, its key at the view's target, one undo
// step that also takes away the asset the import added, and a refused model leaving the scene be.
import { describe, expect, it, vi } from 'vitest';
import { createObject, createScene, defaultKeyframe } from '../core/model/factory.ts';
import { sampleFile } from '../io/models/model-fixtures.ts';
import { TestEditor } from '../../test-support/test-editor.ts';

const editor = () => new TestEditor(createScene([createObject('cube', 'cube-1', 'Cube 1', [defaultKeyframe([0, 0, 0])])]));

describe('TestEditor: import a model', () => {
  it('adds a model object at the orbit target, named after the file, fitted to 2 units, selected', async () => {
    const e = editor();
    e.view.orbitTarget = [3, 1.5, -2];
    expect(await e.importModel([sampleFile('BoxTextured')])).toEqual([]);
    expect(e.objects).toHaveLength(2);
    expect(e.selected).toMatchObject({ type: 'model', name: 'BoxTextured', asset: e.doc.assets?.[0]?.id });
    expect(e.selected?.keyframes).toHaveLength(1);
    expect(e.key?.position).toEqual([3, 1.5, -2]);
    expect(e.doc.assets).toHaveLength(1);
    // The sample box is 1 unit wide: fitted to 2.
    expect(e.selected?.scale).toBeCloseTo(2, 6);
  });

  it('is one undo step that takes away the object and the asset it added; Redo brings both back', async () => {
    const e = editor();
    await e.importModel([sampleFile('Box')]);
    e.undo();
    expect(e.objects.map((o) => o.id)).toEqual(['cube-1']);
    expect(e.doc.assets ?? []).toEqual([]);
    e.redo();
    expect(e.objects).toHaveLength(2);
    expect(e.doc.assets).toHaveLength(1);
  });

  it('a second import of the same model shares its asset; its undo keeps the asset the first uses', async () => {
    const e = editor();
    await e.importModel([sampleFile('Box')]);
    await e.importModel([sampleFile('Box')]);
    expect(e.objects.map((o) => o.id)).toEqual(['cube-1', 'model-1', 'model-2']);
    expect(e.doc.assets).toHaveLength(1);
    e.undo();
    expect(e.objects.map((o) => o.id)).toEqual(['cube-1', 'model-1']);
    expect(e.doc.assets).toHaveLength(1);
  });

  it('refuses a corrupt model with a reason and leaves the scene and history as they were', async () => {
    const e = editor();
    const before = e.doc;
    const errors = await e.importModel([{ name: 'broken.glb', bytes: new Uint8Array([0x67, 0x6c, 0x54, 0x46, 2, 0, 0, 0, 99, 0, 0, 0]) }]);
    expect(errors.length).toBeGreaterThan(0);
    expect(e.doc).toBe(before);
    expect(e.editor.canUndo).toBe(false);
  });

  it('without "Fit to 2 units" keeps the model at its own size', async () => {
    const e = editor();
    await e.importModel([sampleFile('Box')], false);
    expect(e.selected?.scale).toBeUndefined();
  });

  it('File ▸ Fit imported models to 2 units is on by default; turned off, an import keeps the model at scale 1', async () => {
    const e = editor();
    expect(e.editor.fitImports).toBe(true);
    e.editor.setFitImports(false);
    expect(e.editor.fitImports).toBe(false);
    await e.importModel([sampleFile('Box')]);
    expect(e.selected?.scale).toBeUndefined();
    e.editor.setFitImports(true);
    await e.importModel([sampleFile('Box')]);
    expect(e.selected?.scale).toBe(2);
  });

  it('sets the model scale and pivot on the object, one undo step each; refuses them on a cube', async () => {
    const e = editor();
    await e.importModel([sampleFile('Box')]);
    expect(e.editor.setModelFields({ scale: 3.5 })).toBeUndefined();
    expect(e.editor.setModelFields({ pivot: [0, -0.5, 0] })).toBeUndefined();
    expect(e.selected).toMatchObject({ scale: 3.5, pivot: [0, -0.5, 0] });
    e.undo();
    expect(e.selected?.pivot).toBeUndefined();
    expect(e.selected?.scale).toBe(3.5);
    e.select(0);
    expect(e.editor.setModelFields({ scale: 2 })).toMatch(/only a model/);
    expect(e.objects[0]?.scale).toBeUndefined();
  });

  it('gives the object list a model\'s triangles and megabytes, also for a model it did not import', async () => {
    const e = editor();
    await e.importModel([sampleFile('BoxTextured')]);
    expect(e.editor.modelSize(1)).toMatch(/^12 triangles, 0\.\d\d MB$/);
    expect(e.editor.modelSize(0)).toBeUndefined();
    const opened = new TestEditor(e.doc);
    const version = opened.editor.modelSizesVersion;
    expect(opened.editor.modelSize(1)).toMatch(/^0\.\d\d MB$/); // read in the background
    await vi.waitFor(() => expect(opened.editor.modelSizesVersion).toBeGreaterThan(version));
    expect(opened.editor.modelSize(1)).toMatch(/^12 triangles, 0\.\d\d MB$/);
  });
});
