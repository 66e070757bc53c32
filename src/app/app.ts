// Wiring: the viewport, the editor, the panels, the global shortcuts and window.inbetween.
import { toSceneJson } from '../core/model/write.ts';
import { downloadBlob, downloadGltf, exportBaseName, viewImage } from '../io/export-files.ts';
import { download, sceneFileBlob } from '../io/files.ts';
import { exportVideo } from '../io/video/export-video.ts';
import { commandForKey } from '../ui/commands.ts';
import { showAbout, showManual, showShortcuts } from '../ui/dialogs.ts';
import { visibleLines } from '../ui/display-text.ts';
import { isTyping } from '../ui/dom.ts';
import { createKeyframePanel } from '../ui/keyframe-panel.ts';
import { createMenubar } from '../ui/menubar.ts';
import { createObjectList } from '../ui/object-list.ts';
import { createTimeline } from '../ui/timeline.ts';
import { createToolbar } from '../ui/toolbar.ts';
import { showVideoDialog } from '../ui/video-dialog.ts';
import { Viewport } from '../viewport/viewport.ts';
import { installBenchHooks } from './bench-hooks.ts';
import { demoScene } from './demo.ts';
import { Editor } from './editor.ts';
import { createFileSession } from './file-session.ts';

export interface InbetweenAutomation {
  getScene(): Record<string, unknown>;
  getTime(): number;
  getState(): string;
  /** The view's camera (world position, orbit target, vertical field of view in degrees), for tests. */
  getCamera(): { position: number[]; target: number[]; fov: number; near: number; far: number };
}

declare global {
  interface Window {
    inbetween: InbetweenAutomation;
  }
}

/** Commands whose shortcuts work even while the user types in a field. */
const ANYWHERE = new Set(['new', 'open', 'save', 'save-as', 'export-json', 'manual']);

const el = (id: string): HTMLElement => {
  const e = document.getElementById(id);
  if (!e) throw new Error(`missing #${id}`);
  return e;
};

export function startApp(): Editor {
  const viewport = new Viewport(el('viewport'));
  const editor = new Editor(demoScene(), viewport);

  createMenubar(el('menubar'), editor);
  createToolbar(el('toolbar'), editor);
  const list = createObjectList(el('objects-panel'), editor);
  createKeyframePanel(el('keyframe-panel'), editor);
  createTimeline(el('timeline'), editor);

  const status = el('status');
  const say = (text: string) => { status.textContent = visibleLines(text); }; // messages quote names
  const session = createFileSession(editor, say);
  const files = session.files;

  editor.hooks = {
    newScene: () => session.newScene(),
    open: () => session.open(),
    save: (saveAs) => session.save(saveAs),
    exportJson: () => { void sceneFileBlob(editor.doc).then(({ blob }) => download(blob, files.fileName)); },
    exportFile: (kind) => {
      const base = exportBaseName(files.fileName);
      if (kind === 'glb' || kind === 'gltf') say(`Exported ${downloadGltf(editor.doc, base, kind)}`);
      else if (kind === 'video') {
        editor.pause();
        showVideoDialog(editor.doc.fps, async (request, onProgress, signal) => {
          try {
            const blob = await exportVideo(editor.doc, viewport, { ...request, onProgress, signal });
            downloadBlob(blob, `${base}.${request.format}`);
            say(`Exported ${base}.${request.format}`);
          } finally {
            editor.seek(editor.timeSec); // the view shows the playhead's poses again
          }
        });
      } else if (kind === 'png') void viewImage(viewport).then((blob) => { downloadBlob(blob, `${base}.png`); say(`Exported ${base}.png`); });
    },
    showManual, showShortcuts, showAbout,
    startRename: () => list.startRename(),
  };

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
    c.run(editor);
  });

  const automation: InbetweenAutomation = Object.freeze({
    getScene: () => toSceneJson(editor.doc),
    getTime: () => editor.timeSec,
    getState: () => editor.playState,
    getCamera: () => {
      const c = viewport.camera;
      return { position: c.position.toArray(), target: viewport.controls.target.toArray(), fov: c.fov, near: c.near, far: c.far };
    },
  });
  const bench = new URLSearchParams(location.search).has('bench');
  // The automation surface appears once the autosaved session is back, so a test never reads
  // the start-up scene that the restore is about to replace.
  void session.start({ autosave: !bench }).finally(() => { window.inbetween = automation; });
  // The benchmark drives the frames itself.
  if (bench) {
    installBenchHooks(editor);
    return editor;
  }

  const loop = (now: number) => {
    editor.frame(now);
    requestAnimationFrame(loop);
  };
  requestAnimationFrame(loop);
  return editor;
}
