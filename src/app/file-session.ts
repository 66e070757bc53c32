// The file side of a session: New, Open (menu, Ctrl+O, dropping a file), Save and Save As, the
// window title with the file name and an unsaved marker, asking before unsaved work is dropped,
// and the autosave that brings the last state back on reload. Big files and big autosaves load in
// a worker behind a progress dialog (io/scene-loader.ts); the open scene stays as it is until the
// new one is complete, and Cancel keeps it.
import { createScene } from '../core/model/factory.ts';
import type { ListSplice } from '../core/model/list-splice.ts';
import type { SceneDocument, SceneObject } from '../core/model/types.ts';
import { Autosave, type AutosaveStats, type AutosaveStatus, type StoredCopy } from '../io/autosave.ts';
import { SceneFiles } from '../io/files.ts';
import { loadScene, type LoadedScene } from '../io/scene-loader.ts';
import { visibleText } from '../ui/display-text.ts';
import { showConfirm, showMessage } from '../ui/dialogs.ts';
import { hideNotice, showNotice } from '../ui/notice-banner.ts';
import { showProgress } from '../ui/progress-dialog.ts';
import { SceneMotion } from '../core/motion/scene-motion.ts';
import type { Editor } from './editor.ts';

/** A loaded scene with its motion adopted, ready to be swapped in. */
interface Staged {
  readonly loaded: LoadedScene;
  readonly motion: SceneMotion;
  readonly adoptMs: number;
}

/** Resolves in a later task (scheduler.yield where there is one): what the page must draw or hear first goes in between. */
function nextTask(): Promise<void> {
  const s = (globalThis as { scheduler?: { yield?: () => Promise<void> } }).scheduler;
  if (s?.yield) return s.yield();
  return new Promise((resolve) => {
    const c = new MessageChannel();
    c.port1.onmessage = () => resolve();
    c.port2.postMessage(undefined);
  });
}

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

const NOT_SAVING = (reason: string) => `Changes are not being saved automatically: ${reason}. Save to a file to keep them.`;
const CONFLICT_TEXT = 'Another tab saved newer work to the autosave. This tab\'s changes stay here but are not saved automatically until you choose: reload that work into this tab (this tab\'s unsaved changes are dropped), or keep this tab\'s work, and the other work is kept as a copy.';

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
  const persist = (change?: { previous: readonly SceneObject[]; splice: ListSplice }) =>
    autosave?.schedule(editor.doc, { fileName: files.fileName, dirty: isDirty() }, change);
  // The store's splice goes along, so the save compares only the objects an edit changed.
  editor.store.subscribe((_doc, previous, splice) => { title(); persist(splice && { previous: previous.objects, splice }); });

  const replace = (doc: SceneDocument, name: string) => {
    files.fileName = name;
    editor.load(doc);
    clean = editor.store.position;
    title();
    persist();
  };

  /**
   * The motion of a loaded scene, adopted aside in a task of its own (tens of milliseconds at
   * 100,000 objects), after the task that closed the progress dialog: the open scene stays as it
   * is meanwhile, and the swap (swapIn) only takes it over.
   */
  const stage = async (loaded: LoadedScene): Promise<Staged> => {
    await nextTask();
    const t0 = performance.now();
    const motion = new SceneMotion();
    motion.adopt(loaded.doc.objects, loaded.motions, loaded.hot, loaded.tables);
    const adoptMs = performance.now() - t0;
    await nextTask();
    return { loaded, motion, adoptMs };
  };

  /** The loaded scene replaces the open one in one task, with the motion the loader prepared. */
  const swapIn = ({ loaded, motion, adoptMs }: Staged, name: string) => {
    files.fileName = name;
    const t0 = performance.now();
    editor.motion.takeFrom(motion);
    editor.view.offerPaths(loaded.paths, { objects: loaded.doc.objects, kinds: loaded.kinds });
    editor.load(loaded.doc, loaded.poses);
    // Where the open's time went (scene-loader.ts LoadTimes, and the swap's parts), for the
    // browser tests and the profiler.
    performance.mark('inbetween:open-times', { detail: { ...loaded.times, adopt: adoptMs, swap: performance.now() - t0 } });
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
    void loadScene({ kind: 'file', file }, { signal: control.signal, onProgress: progress.set, inPage: file.size <= IN_PAGE_BYTES }).then(async (r) => {
      progress.close();
      let staged: Staged | undefined;
      try {
        staged = r.kind === 'loaded' ? await stage(r) : undefined;
      } catch (e) {
        // A motion that does not fit its objects (a bug): the open scene stays, and it is said.
        loading = undefined;
        return showMessage(`Could not open ${file.name}`, e instanceof Error ? e.message : String(e));
      }
      loading = undefined;
      if (staged) {
        const go = () => {
          swapIn(staged, file.name);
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
    swapIn(await stage(r), r.session.fileName);
    store.adopt(r.doc, r.session, r.session.leftovers, r.session.generation);
    clean = r.session.dirty ? -1 : editor.store.position;
    title();
    return 'go-on';
  };

  const save = (saveAs: boolean) => {
    const doc = editor.doc;
    const position = editor.store.position;
    void files.save(doc, saveAs).then((saved) => {
      if (!saved) return; // the picker was cancelled: nothing written, the work stays unsaved
      clean = position;
      title();
      persist();
      say(`Saved ${saved.name}`);
      if (saved.oversized) {
        showMessage(`${saved.name} is too large to open again`, `It was written, but a scene file may have at most 64 MB besides its models (and 400 MB with them), so Inbetween cannot open it again as it is. The autosave keeps the scene; remove objects, keys or models to make the file smaller.`);
      }
    }, (e: unknown) => showMessage(`Could not save ${files.fileName}`, `${String(e)}\n${autosave && !autosave.inConflict ? 'The autosave still has your work; try' : 'Your work is still in this tab; try'} Save As… to write elsewhere.`));
  };

  /** The warning while storage refuses: persistent, with Save in it, gone once a write lands. */
  const onStatus = (s: AutosaveStatus) => {
    if (s.kind === 'ok') {
      hideNotice('autosave-off');
      say('Autosave works again');
    } else if (s.kind === 'failing') {
      showNotice('autosave-off', 'Autosave failed.', NOT_SAVING(s.reason), [{ label: 'Save', run: () => save(false) }]);
    } else {
      showNotice('tab-conflict', 'Newer work in another tab.', CONFLICT_TEXT, [
        { label: 'Reload their work', run: () => void reloadTheirs() },
        { label: 'Keep mine as a new copy', run: keepMine },
      ]);
    }
  };

  /** "Reload their work": the autosave (the other tab's) replaces this tab's scene. */
  const reloadTheirs = async () => {
    const store = autosave;
    if (!store || restoring) return say('Not yet: the autosaved scene is still being restored');
    hideNotice('tab-conflict');
    store.dropMine();
    autosave = undefined; // the restored scene is what the store holds: nothing to write
    if (await restore(store) === 'keep-off') return;
    autosave = store;
    say('Reloaded the work of the other tab');
    void offerCopies(store);
  };

  /** "Keep mine as a new copy": this tab's scene becomes the autosave, the other tab's is put aside. */
  const keepMine = () => {
    const store = autosave;
    if (!store || restoring) return say('Not yet: the autosaved scene is still being restored');
    hideNotice('tab-conflict');
    store.keepMine(editor.doc, { fileName: files.fileName, dirty: isDirty() });
    say('This tab\'s work is the autosave now; the other tab\'s work is kept as a copy');
  };

  /** After a restore: work put aside when two tabs disagreed is offered, never dropped unasked. */
  const offerCopies = async (store: Autosave) => {
    let copies: StoredCopy[];
    try {
      copies = await store.copies();
    } catch {
      return; // storage refused the read: the copies stay where they are, for the next start
    }
    const copy = copies[0];
    if (!copy) return hideNotice('autosave-copy');
    const checked = Autosave.checkCopy(copy);
    const what = checked === 'unreadable' ? 'it is damaged and cannot be opened'
      : `${checked.fileName}, ${checked.doc.objects.length} object${checked.doc.objects.length === 1 ? '' : 's'}, kept ${new Date(copy.savedAt).toLocaleString()}`;
    const more = copies.length > 1 ? ` (${copies.length} copies in all; this is the newest)` : '';
    const actions = [
      ...(checked === 'unreadable' ? [] : [{
        label: 'Open the copy', run: () => {
          // The scene open now is put aside in its place, in the same transaction.
          hideNotice('autosave-copy');
          const a = autosave;
          autosave = undefined;
          files.fileName = checked.fileName;
          editor.load(checked.doc);
          files.forget();
          clean = -1;
          title();
          autosave = a;
          a?.keepMine(checked.doc, checked, copy.id);
          say('Opened the kept copy; the scene open before is kept as a copy');
          setTimeout(() => void offerCopies(store), 500);
        },
      }]),
      {
        label: 'Delete the copy', run: () => showConfirm('Delete the kept copy?', `The copy (${what}) is deleted for good.`, 'Delete the copy', () => {
          hideNotice('autosave-copy');
          void store.deleteCopy(copy.id).then(() => offerCopies(store), (e: unknown) => showMessage('The copy was not deleted', String(e)));
        }),
      },
      { label: 'Later', run: () => hideNotice('autosave-copy') },
    ];
    showNotice('autosave-copy', 'Another autosaved copy exists.', `Work from another tab was kept aside: ${what}${more}.`, actions);
  };

  title();
  return {
    files,
    get dirty() { return isDirty(); },
    newScene: () => restoring ? say('Not yet: the autosaved scene is still being restored') : unlessDirty('Start a new scene', () => { replace(createScene(), 'scene.inbetween.json'); files.forget(); say('New scene'); }),
    open: () => unlessDirty('Open another file', () => { void files.pick().then((file) => { if (file) openFile(file, false); }); }),
    save,
    start: async ({ autosave: on }) => {
      if (!on) return;
      const store = await Autosave.start();
      // Private mode, storage switched off: said once, and the editor works without autosave.
      if (!(store instanceof Autosave)) return void showNotice('autosave-off', 'Autosave is off.', NOT_SAVING(store.unavailable), [{ label: 'Save', run: () => save(false) }]);
      window.inbetweenAutosave = store;
      store.onStatus = onStatus;
      // Autosave stays off this session: nothing of it (failures, other tabs) needs a choice here.
      if (await restore(store) === 'keep-off') return void (store.onStatus = () => {});
      // Saving starts only now: nothing written meanwhile can clobber what was being restored.
      autosave = store;
      persist();
      void offerCopies(store);
    },
  };
}
