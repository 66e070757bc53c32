// The file side of a session: New, Open (menu, Ctrl+O, dropping a file), Save and Save As, the
// window title with the file name and an unsaved marker, asking before unsaved work is dropped,
// and the autosave that brings the last state back on reload.
import { createScene } from '../core/model/factory.ts';
import type { SceneDocument } from '../core/model/types.ts';
import { Autosave, type AutosaveStats } from '../io/autosave.ts';
import { readScene, SceneFiles, type OpenResult } from '../io/files.ts';
import { showConfirm, showMessage } from '../ui/dialogs.ts';
import type { Editor } from './editor.ts';

declare global {
  interface Window {
    /** For tests and the bench: what the autosave did (read-only figures). */
    inbetweenAutosave?: { readonly stats: AutosaveStats; flush(): void };
  }
}

export interface FileSession {
  readonly files: SceneFiles;
  readonly dirty: boolean;
  newScene(): void;
  open(): void;
  save(saveAs: boolean): void;
  /** Restores the autosaved session (if any) and starts autosaving. */
  start(options: { autosave: boolean }): Promise<void>;
}

export function createFileSession(editor: Editor, say: (text: string) => void): FileSession {
  const files = new SceneFiles();
  // The history position of the document as last opened or saved (DocumentStore.position): undo
  // and redo back to it are clean again; anything else is unsaved work. -1: nothing is clean.
  let clean = editor.store.position;
  let autosave: Autosave | undefined;
  const isDirty = () => editor.store.position !== clean;

  const title = () => {
    document.title = `${isDirty() ? '• ' : ''}${files.fileName} – Inbetween`;
  };
  const persist = () => autosave?.schedule(editor.doc, { fileName: files.fileName, dirty: isDirty() });
  editor.store.subscribe(() => { title(); persist(); });

  const replace = (doc: SceneDocument, name: string) => {
    files.fileName = name;
    editor.load(doc);
    clean = editor.store.position;
    title();
    persist();
  };

  /** Runs `go` at once, or after the user agreed to drop the unsaved changes. */
  const unlessDirty = (action: string, go: () => void) => {
    if (!isDirty()) return go();
    showConfirm('Discard unsaved changes?', `${files.fileName} has changes that are not saved. ${action} anyway and lose them?`, 'Discard changes', go);
  };

  const opened = (r: OpenResult) => {
    if (!r) return;
    if (r.ok) { replace(r.doc, r.name); say(`Opened ${r.name}`); }
    else showMessage(`Could not open ${r.name}`, r.errors.join('\n'));
  };

  // Dropping a file onto the window opens it (after asking, when there is unsaved work).
  window.addEventListener('dragover', (e) => {
    if (e.dataTransfer?.types.includes('Files')) { e.preventDefault(); e.dataTransfer.dropEffect = 'copy'; }
  });
  window.addEventListener('drop', (e) => {
    const file = e.dataTransfer?.files[0];
    if (!file) return;
    e.preventDefault();
    void file.text().then((text) => {
      const r = readScene(text, file.name);
      if (r?.ok) unlessDirty('Open', () => { files.forget(); opened(r); });
      else opened(r);
    });
  });

  window.addEventListener('beforeunload', (e) => {
    autosave?.flush();
    if (isDirty()) { e.preventDefault(); e.returnValue = ''; }
  });

  title();
  return {
    files,
    get dirty() { return isDirty(); },
    newScene: () => unlessDirty('Start a new scene', () => { replace(createScene(), 'scene.inbetween.json'); files.forget(); say('New scene'); }),
    open: () => unlessDirty('Open another file', () => { void files.open().then(opened); }),
    save: (saveAs) => {
      const doc = editor.doc;
      const position = editor.store.position;
      void files.save(doc, saveAs).then((name) => {
        if (!name) return;
        clean = position;
        title();
        persist();
        say(`Saved ${name}`);
      }, (e: unknown) => showMessage(`Could not save ${files.fileName}`, `${String(e)}\nThe autosave still has your work; try Save As… to write elsewhere.`));
    },
    start: async ({ autosave: on }) => {
      if (!on) return;
      autosave = await Autosave.open();
      if (!autosave) return;
      window.inbetweenAutosave = autosave;
      try {
        const r = await autosave.restore();
        if (r === 'unreadable') say('The autosaved scene could not be read; it is replaced by this one');
        else if (r !== 'none') {
          files.fileName = r.fileName;
          autosave.adopt(r.doc);
          editor.load(r.doc);
          clean = r.dirty ? -1 : editor.store.position;
          title();
        }
      } catch {
        say('The autosaved scene could not be read; it is replaced by this one');
      }
      persist();
    },
  };
}
