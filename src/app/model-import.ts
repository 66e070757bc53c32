// The page side of importing a model (issue 15 §1): File ▸ Import model… (Ctrl+I) and the
// toolbar button open a file chooser; dropping a .glb, or a .gltf with the files it names, onto
// the window or the view imports it instead of opening it as a scene. "Fit to 2 units" is on
// unless File ▸ Fit imported models to 2 units is turned off (app/fit-imports.ts): a model arrives
// at a size that fits the view whatever its units. A refused model says why in a message and
// leaves the scene as it was.
import { chooseFiles } from '../io/file-chooser.ts';
import { showMessage } from '../ui/dialogs.ts';
import type { Editor } from './editor.ts';
import type { View } from './view.ts';

export const isModelFile = (name: string): boolean => /\.(glb|gltf)$/i.test(name);

/** Reads `files` (the model first, whatever order they came in) and imports them; one undo step. */
export async function importFiles(editor: Editor<View>, files: readonly File[], say: (text: string) => void): Promise<void> {
  const model = files.find((f) => isModelFile(f.name));
  if (!model) return;
  const ordered = [model, ...files.filter((f) => f !== model)];
  const read = await Promise.all(ordered.map(async (f) => ({ name: f.name, bytes: new Uint8Array(await f.arrayBuffer()) })));
  const errors = await editor.importModel(read);
  if (errors.length > 0) {
    say(`Could not import ${model.name}`);
    showMessage(`Could not import ${model.name}`, errors.join('\n'));
  } else {
    say(`Imported ${editor.doc.objects[editor.doc.objects.length - 1]?.name ?? model.name}`);
  }
}

/** The file chooser of File ▸ Import model…: a model and, for a .gltf, the files it names. */
export function chooseModelFiles(editor: Editor<View>, say: (text: string) => void): void {
  void chooseFiles('.glb,.gltf,.bin,.png,.jpg,.jpeg,.webp,.ktx2', { multiple: true, label: 'Import model' }).then((files) => {
    if (files && files.length > 0) void importFiles(editor, files, say);
  });
}

/**
 * Drops of a model: taken in the capture phase, ahead of the file session's drop (which opens a
 * scene), only when one of the dropped files is a .glb or .gltf.
 */
export function installModelDrop(editor: Editor<View>, say: (text: string) => void): void {
  window.addEventListener('drop', (e) => {
    const files = [...(e.dataTransfer?.files ?? [])];
    if (!files.some((f) => isModelFile(f.name))) return;
    e.preventDefault();
    e.stopImmediatePropagation();
    void importFiles(editor, files, say);
  }, { capture: true });
}
