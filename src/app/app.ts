// Wiring: the viewport, the editor, the shell (files, exports, clipboard, help and dialogs: the
// ShellApi the menus and keys call), the panels, the global shortcuts and window.inbetween.
import { toSceneJson } from '../core/model/write.ts';
import { downloadGltf, exportBaseName, viewImage } from '../io/export-files.ts';
import { download, sceneFileBlob } from '../io/files.ts';
import { useBundledDecoders } from '../io/models/decoder-files.ts';
import { exportVideo } from '../io/video/export-video.ts';
import { command, commandForKey } from '../ui/commands.ts';
import { showAbout, showManual, showMessage, showShortcuts } from '../ui/dialogs.ts';
import { isTyping } from '../ui/dom.ts';
import { createKeyframePanel } from '../ui/keyframe-panel.ts';
import { createMenubar } from '../ui/menubar.ts';
import type { ShellApi } from '../ui/editor-api.ts';
import { showSceneSettings } from '../ui/scene-settings-dialog.ts';
import { showFitToDuration } from '../ui/fit-duration-dialog.ts';
import { showScaleKeysDialog } from '../ui/scale-keys-dialog.ts';
import { createObjectList } from '../ui/object-list.ts';
import { createStatusLine } from '../ui/status-line.ts';
import { createTimeline } from '../ui/timeline.ts';
import { createToolbar } from '../ui/toolbar.ts';
import { showVideoDialog } from '../ui/video-dialog.ts';
import { Viewport } from '../viewport/viewport.ts';
import { sceneCameraAt } from '../viewport/scene-camera.ts';
import { copyToClipboard, installClipboard, pasteFromClipboard } from './clipboard.ts';
import { demoScene } from './demo.ts';
import { Editor } from './editor.ts';
import { createFileSession } from './file-session.ts';
import { workAheadInWorkers } from './tables-ahead.ts';
import { chooseModelFiles, installModelDrop } from './model-import.ts';

export interface InbetweenAutomation {
  getScene(): Record<string, unknown>;
  getTime(): number;
  getState(): string;
  /** The ids of the selected objects and the selected keys as `{ object, key }` (keys from 0; SPEC §7). */
  getSelection(): { objects: string[]; keys: { object: string; key: number }[] };
  /** The view's camera (world position, orbit target, vertical field of view in degrees; orthographic or not), for tests. */
  getCamera(): { position: number[]; target: number[]; fov: number; near: number; far: number; projection: 'perspective' | 'orthographic' };
  /** The view's last frame, for tests: its draw calls, and whether every model of the scene is parsed and drawn. */
  /** posesSettled: every pose is evaluated for the playhead (no evaluation in slices under way, Editor.posesPerTask). */
  getView(): { drawCalls: number; modelsReady: boolean; posesSettled: boolean };
}

declare global {
  interface Window {
    inbetween: InbetweenAutomation;
  }
}

/** Commands whose shortcuts work even while the user types in a field. */
const ANYWHERE = new Set(['new', 'open', 'save', 'save-as', 'export-json', 'export-video', 'manual']);

const el = (id: string): HTMLElement => {
  const e = document.getElementById(id);
  if (!e) throw new Error(`missing #${id}`);
  return e;
};

export function startApp(): Editor<Viewport> {
  useBundledDecoders(); // glTF Transform's Draco decoder, from this origin (the view's are in viewport/model-decoders.ts)
  const editor = new Editor(demoScene(), (session) => new Viewport(el('viewport'), session));
  const viewport = editor.view;
  // The shell's commands run later, from menus and keys: by then the file session and the object
  // list below exist.
  const shell: ShellApi = {
    newScene: () => session.newScene(),
    open: () => session.open(),
    importModel: () => chooseModelFiles(editor, say),
    save: () => session.save(false),
    saveAs: () => session.save(true),
    exportJson: () => { void sceneFileBlob(editor.doc).then(({ blob }) => download(blob, files.fileName)); },
    exportFile: (kind) => {
      const base = exportBaseName(files.fileName);
      if (kind === 'glb' || kind === 'gltf') {
        // A camera node's aspect is the one the user renders at: the video export's size.
        const size = editor.session.exportSize;
        void downloadGltf(editor.doc, base, kind, size.width / size.height).then((r) => {
          if (r.ok) say(`Exported ${r.name}`);
          else showMessage('Export glTF', r.message);
        });
      } else if (kind === 'video') {
        editor.pause();
        showVideoDialog(editor.doc.fps, async (request, onProgress, signal) => {
          // A scene camera is looked up when the export starts: the one chosen, where it is now.
          const through = request.camera === undefined ? -1 : editor.doc.objects.findIndex((o) => o.id === request.camera && o.type === 'camera');
          if (request.camera !== undefined && through < 0) throw new Error('the chosen camera is no longer in the scene');
          const camera = through >= 0 ? sceneCameraAt(editor.motion, through) : undefined;
          const blob = await exportVideo(editor.doc, viewport, { ...request, camera, onProgress, signal });
          download(blob, `${base}.${request.format}`);
          say(`Exported ${base}.${request.format}`);
        }, editor.doc.objects.filter((o) => o.type === 'camera').map((o) => ({ id: o.id, name: o.name })), editor);
      } else if (kind === 'png') void viewImage(viewport, editor.doc, editor.timeSec).then((blob) => { download(blob, `${base}.png`); say(`Exported ${base}.png`); });
    },
    showManual, showShortcuts, showAbout,
    showSceneSettings: () => { showSceneSettings(editor); },
    showFitToDuration: () => { showFitToDuration(editor); },
    showScaleKeys: () => { showScaleKeysDialog(editor); },
    startRename: () => list.startRename(),
    copy: () => copyToClipboard(editor, say),
    paste: () => pasteFromClipboard(editor, refusedPaste),
  };
  createMenubar(el('menubar'), editor, shell);
  createToolbar(el('toolbar'), editor, shell);
  const list = createObjectList(el('objects-panel'), editor);
  createKeyframePanel(el('keyframe-panel'), editor, shell);
  createTimeline(el('timeline'), editor);

  const say = createStatusLine(el('status'));
  editor.say = say;
  const refusedPaste = (message: string) => {
    say('Nothing pasted');
    showMessage('Nothing pasted', message);
  };
  installClipboard(editor, refusedPaste);
  // Before the file session's own drop listener: a dropped model is imported, not opened.
  installModelDrop(editor, say);
  const session = createFileSession(editor, say);
  const files = session.files;

  // Escape during a drag in the view puts the document back as it was before the drag.
  window.addEventListener('keydown', (e) => {
    if (e.key === 'Escape' && editor.cancelDrag()) e.preventDefault();
  });

  // Ctrl+Shift+V is also the browser's "paste as plain text": taken here in the capture phase,
  // before any field sees it, so it moves focus to the 3D view from a field and pastes nothing.
  const focusView = command('focus-view');
  window.addEventListener('keydown', (e) => {
    if (!focusView.keys?.(e) || document.querySelector('dialog[open]')) return;
    e.preventDefault();
    focusView.run(editor, shell);
  }, { capture: true });

  document.addEventListener('keydown', (e) => {
    if (e.defaultPrevented || document.querySelector('dialog[open]')) return;
    const inView = e.target === viewport.element || viewport.element.contains(e.target as Node);
    const c = commandForKey(e, inView);
    if (!c || (c.enabled && !c.enabled(editor))) return;
    // While typing only the file commands and the manual act; the field keeps every other key
    // (Ctrl+Z there undoes the typing).
    if (isTyping(e.target) && !ANYWHERE.has(c.id)) return;
    // Space and Enter on a focused button press that button; sliders, radios and checkboxes keep
    // their own keys.
    if ((e.key === ' ' || e.key === 'Enter') && e.target instanceof HTMLButtonElement) return;
    if (e.target instanceof HTMLInputElement && !e.ctrlKey && !e.metaKey && !ANYWHERE.has(c.id)) return;
    e.preventDefault();
    c.run(editor, shell);
  });

  const automation: InbetweenAutomation = Object.freeze({
    getView: () => ({ drawCalls: viewport.drawCalls, modelsReady: viewport.modelsSettled, posesSettled: editor.posesSettled }),
    getScene: () => toSceneJson(editor.doc),
    getTime: () => editor.timeSec,
    getState: () => editor.playState,
    getSelection: () => {
      const sel = editor.selection;
      return { objects: [...sel.objects], keys: sel.keys.map((r) => ({ object: r.object, key: r.key })) };
    },
    getCamera: () => {
      const c = viewport.camera;
      return { position: c.position.toArray(), target: viewport.controls.target.toArray(), fov: c.fov, near: c.near, far: c.far, projection: viewport.projection };
    },
  });
  // Idle time, nearest need first: the arc-length pieces of the segments the playhead enters next
  // (core/motion/ahead.ts, so Play right after an open finds them), then the piece each playing
  // object needs next (derived ahead, so a frame copies it), then the segments no frame has needed
  // yet in object order (so a later jump of the playhead finds them). The ?bench page does this too:
  // it is the editor's work, not the drawing's. At most 20 ms per idle period, and 10 ms of it left
  // clear: on a loaded machine the wall time of a task stretches (the workers of the work ahead,
  // app/tables-ahead.ts, run beside it too), and a whole 50 ms idle period would become a long
  // task. While playing with the workers, the first two are handed over (a few ms).
  workAheadInWorkers(editor);
  const idle = (deadline: IdleDeadline) => {
    const end = performance.now() + 20;
    const left = () => Math.min(deadline.timeRemaining() - 10, end - performance.now());
    while (left() > 0 && (editor.buildAhead(Math.min(20, left()), 3) > 0
      || editor.motion.deriveAhead(64) + editor.motion.buildAhead(32) > 0));
    requestIdleCallback(idle);
  };
  requestIdleCallback(idle);
  const bench = new URLSearchParams(location.search).has('bench');
  // The automation surface appears once the autosaved session is back, so a test never reads
  // the start-up scene that the restore is about to replace.
  void session.start({ autosave: !bench }).finally(() => { window.inbetween = automation; });
  // The benchmark drives the frames itself. Its hooks are loaded only here, so Vite splits them
  // into a chunk of their own and the product never downloads them.
  if (bench) {
    void import('../../bench/page-hooks.ts').then(
      ({ installBenchHooks }) => installBenchHooks(editor, viewport),
      (error: unknown) => showMessage('Benchmark', `The benchmark hooks did not load: ${String(error)}`),
    );
    return editor;
  }

  const loop = (now: number) => {
    editor.frame(now);
    requestAnimationFrame(loop);
  };
  requestAnimationFrame(loop);
  return editor;
}
