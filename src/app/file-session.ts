// The file side of a session: New, Open (menu, Ctrl+O, dropping a file), Save and Save As, the
// window title with the file name and an unsaved marker, asking before unsaved work is dropped,
// and the autosave that brings the last state back on reload. Big files and big autosaves load in
// a worker behind a progress dialog (io/scene-loader.ts); the open scene stays as it is until the
// new one is complete, and Cancel keeps it.
import { createScene } from '../core/model/factory.ts';
import type { SceneDocument } from '../core/model/types.ts';
import { Autosave, type AutosaveStats } from '../io/autosave.ts';
import { SceneFiles } from '../io/files.ts';
import { loadScene, type LoadedScene } from '../io/scene-loader.ts';
import { visibleText } from '../ui/display-text.ts';
import { showConfirm, showMessage } from '../ui/dialogs.ts';
import { showProgress } from '../ui/progress-dialog.ts';
import type { Editor } from './editor.ts';

declare global {
  interface Window {
    /** For tests and the bench: what the autosave did (read-only figures). */
    inbetweenAutosave?: { readonly stats: AutosaveStats; flush(): void };
  }
}

/** Files up to this size are read on the page (a few milliseconds; no worker to start). */
const IN_PAGE_BYTES = 256 * 1024;
/** Autosaves of up to this many objects are restored on the page. */
const IN_PAGE_OBJECTS = 1000;

const UNREADABLE_AUTOSAVE = 'The autosaved scene could not be read; it is replaced by this one';
const KEPT_AUTOSAVE = (why: string) =>
  `The autosaved scene could not be restored (${why}). It is kept as it was, and autosave is off until the page is reloaded, so nothing overwrites it. Work done now is kept only if you save it (Save As…).`;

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
  /** The load in progress (one at a time). */
  let loading: AbortController | undefined;
  // While the autosaved scene comes back, New and Open wait: the restore would replace their scene.
  let restoring = false;
  const isDirty = () => editor.store.position !== clean;

  const title = () => {
    document.title = `${isDirty() ? '• ' : ''}${visibleText(files.fileName)} – Inbetween`;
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

  /** The loaded scene replaces the open one at once, with the motion the loader prepared. */
  const swapIn = (loaded: LoadedScene, name: string) => {
    files.fileName = name;
    editor.motion.adopt(loaded.doc.objects, loaded.motions, loaded.hot);
    editor.viewport.offerPaths(loaded.paths);
    editor.load(loaded.doc);
  };

  /** Runs `go` at once, or after the user agreed to drop the unsaved changes. */
  const unlessDirty = (action: string, go: () => void) => {
    if (!isDirty()) return go();
    showConfirm('Discard unsaved changes?', `${files.fileName} has changes that are not saved. ${action} anyway and lose them?`, 'Discard changes', go);
  };

  /**
   * Loads a file behind the progress dialog. `askFirst`: a dropped file asks about unsaved work
   * once it is known to be a scene (a bad one is refused without asking).
   */
  const openFile = (file: File, askFirst: boolean) => {
    if (restoring) return say(`Not opened: the autosaved scene is still being restored`);
    if (loading) return say(`Not opened: ${file.name} waits until the file being opened now is in`);
    performance.mark('inbetween:open-start');
    const control = new AbortController();
    loading = control;
    const progress = showProgress(`Opening ${file.name}`, () => control.abort());
    void loadScene({ kind: 'file', file }, { signal: control.signal, onProgress: progress.set, inPage: file.size <= IN_PAGE_BYTES }).then((r) => {
      progress.close();
      loading = undefined;
      if (r.kind === 'loaded') {
        const go = () => {
          swapIn(r, file.name);
          files.forget();
          clean = editor.store.position;
          title();
          persist();
          say(`Opened ${file.name}`);
          performance.mark('inbetween:opened');
        };
        if (askFirst) unlessDirty('Open', go);
        else go();
      } else if (r.kind === 'refused') showMessage(`Could not open ${file.name}`, r.errors.join('\n'));
      else if (r.kind === 'failed') showMessage(`Could not open ${file.name}`, r.message);
      else if (r.kind === 'cancelled') say(`Opening ${file.name} cancelled; the scene is as it was`);
    });
  };

  // Dropping a file onto the window opens it (after asking, when there is unsaved work).
  window.addEventListener('dragover', (e) => {
    if (e.dataTransfer?.types.includes('Files')) { e.preventDefault(); e.dataTransfer.dropEffect = 'copy'; }
  });
  window.addEventListener('drop', (e) => {
    const file = e.dataTransfer?.files[0];
    if (!file) return;
    e.preventDefault();
    openFile(file, true);
  });

  window.addEventListener('beforeunload', (e) => {
    autosave?.flush(true);
    if (isDirty()) { e.preventDefault(); e.returnValue = ''; }
  });

  /**
   * The autosaved session back: on the page when small, else in the loading worker behind progress.
   * Performance marks bracket it (and each open), for the browser tests and the profiler.
   */
  const restore = async (store: Autosave): Promise<'keep-off' | 'go-on'> => {
    performance.mark('inbetween:restore-start');
    restoring = true;
    try {
      return await restoreFrom(store);
    } catch (e) {
      showMessage('Autosave not restored', KEPT_AUTOSAVE(e instanceof Error ? e.message : String(e)));
      return 'keep-off';
    } finally {
      restoring = false;
      performance.mark('inbetween:restored');
    }
  };
  /**
   * 'keep-off' when the autosave may still hold good work that could not be brought back (the
   * worker failed, storage was blocked): then nothing may write over it this session. Damaged data
   * ('unreadable') is replaced by the session's own.
   */
  const restoreFrom = async (store: Autosave): Promise<'keep-off' | 'go-on'> => {
    if ((await store.storedObjects()) <= IN_PAGE_OBJECTS) {
      const r = await store.restore();
      if (r === 'unreadable') { say(UNREADABLE_AUTOSAVE); return 'go-on'; }
      if (r === 'none') return 'go-on';
      files.fileName = r.fileName;
      editor.load(r.doc);
      clean = r.dirty ? -1 : editor.store.position;
      title();
      return 'go-on';
    }
    // No Cancel: starting without the autosave would overwrite it with the start-up scene.
    const progress = showProgress('Restoring the autosaved scene');
    const r = await loadScene({ kind: 'autosave' }, { onProgress: progress.set });
    progress.close();
    if (r.kind === 'unreadable') { say(UNREADABLE_AUTOSAVE); return 'go-on'; }
    if (r.kind === 'failed') { showMessage('Autosave not restored', KEPT_AUTOSAVE(r.message)); return 'keep-off'; }
    if (r.kind !== 'loaded' || !r.session) return 'go-on';
    swapIn(r, r.session.fileName);
    store.adopt(r.doc, r.session, r.session.leftovers);
    clean = r.session.dirty ? -1 : editor.store.position;
    title();
    return 'go-on';
  };

  title();
  return {
    files,
    get dirty() { return isDirty(); },
    newScene: () => restoring ? say('Not yet: the autosaved scene is still being restored') : unlessDirty('Start a new scene', () => { replace(createScene(), 'scene.inbetween.json'); files.forget(); say('New scene'); }),
    open: () => unlessDirty('Open another file', () => { void files.pick().then((file) => { if (file) openFile(file, false); }); }),
    save: (saveAs) => {
      const doc = editor.doc;
      const position = editor.store.position;
      void files.save(doc, saveAs).then((saved) => {
        if (!saved) return; // the picker was cancelled: nothing written, the work stays unsaved
        clean = position;
        title();
        persist();
        say(`Saved ${saved.name}`);
        if (saved.oversized) {
          showMessage(`${saved.name} is larger than 64 MB`, `It was written, but a scene file may have at most 64 MB, so Inbetween cannot open it again as it is. The autosave keeps the scene; remove objects or keys to make the file smaller.`);
        }
      }, (e: unknown) => showMessage(`Could not save ${files.fileName}`, `${String(e)}\nThe autosave still has your work; try Save As… to write elsewhere.`));
    },
    start: async ({ autosave: on }) => {
      if (!on) return;
      const store = await Autosave.open();
      if (!store) return;
      window.inbetweenAutosave = store;
      if (await restore(store) === 'keep-off') return;
      // Saving starts only now: nothing written meanwhile can clobber what was being restored.
      autosave = store;
      persist();
    },
  };
}
