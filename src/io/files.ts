// Save and open: the scene file text through the browser's file picker or a download; Open only
// picks the file (scene-loader.ts reads it). Autosave lives in autosave.ts; the session around
// them in app/file-session.ts.
import type { SceneDocument } from '../core/model/types.ts';
import { chooseFiles } from './file-chooser.ts';
import { sceneFileText, type SaveReply, type SaveRequest } from './file-text.ts';

interface FileHandle {
  readonly name: string;
  createWritable(): Promise<{ write(data: Blob): Promise<void>; close(): Promise<void>; abort?(reason?: unknown): Promise<void> }>;
}

interface PickerWindow {
  showSaveFilePicker?(options: unknown): Promise<FileHandle>;
}

const PICKER_TYPES = [{ description: 'Inbetween scene', accept: { 'application/json': ['.json'] } }];

/** Scenes up to this many keys are written on the page (milliseconds); bigger ones in the save worker. */
const IN_PAGE_KEYS = 20_000;
/** Objects per piece sent to the save worker: each structured clone on the page stays short. */
const SEND_OBJECTS = 2_000;

/**
 * The file as a Blob. A big scene is written by the save worker: the page only sends the records
 * in pieces (yielding between them), so Save never freezes it (the text of 100,000 objects takes
 * seconds to write).
 */
export function sceneFileBlob(doc: SceneDocument): Promise<{ blob: Blob; oversized: boolean }> {
  const inPage = () => {
    const { text, oversized } = sceneFileText(doc);
    return { blob: new Blob([text], { type: 'application/json' }), oversized };
  };
  let keys = 0;
  for (const o of doc.objects) keys += o.keyframes.length;
  if (keys <= IN_PAGE_KEYS || typeof Worker === 'undefined') return Promise.resolve(inPage());
  return new Promise((resolve, reject) => {
    let worker: Worker;
    try {
      worker = new Worker(new URL('./save-worker.ts', import.meta.url), { type: 'module', name: 'scene writer' });
    } catch {
      return resolve(inPage());
    }
    let started = false;
    let answered = false;
    worker.onmessage = (e: MessageEvent<SaveReply>) => {
      if (e.data.type === 'started') { started = true; return; }
      answered = true;
      worker.terminate();
      if (e.data.type === 'done') resolve({ blob: e.data.blob, oversized: e.data.oversized });
      else reject(new Error(e.data.message));
    };
    worker.onerror = (e) => {
      e.preventDefault();
      worker.terminate();
      if (answered) return;
      answered = true;
      // Only a worker that never started is replaced by writing on the page; one that broke
      // while writing (out of memory) would break the page the same way.
      if (started) reject(new Error(e.message || 'the save worker stopped'));
      else resolve(inPage());
    };
    const send = (m: SaveRequest) => worker.postMessage(m);
    const { objects, ...meta } = doc;
    send({ type: 'begin', meta });
    const piece = (from: number) => {
      if (answered) return;
      send({ type: 'objects', objects: objects.slice(from, from + SEND_OBJECTS) });
      if (from + SEND_OBJECTS < objects.length) setTimeout(() => piece(from + SEND_OBJECTS), 0);
      else send({ type: 'end' });
    };
    piece(0);
  });
}

export interface Saved {
  readonly name: string;
  /** The file is over the 64 MB the editor opens (it was written all the same). */
  readonly oversized: boolean;
}

/** The user closed the picker (a DOMException named AbortError): not an error to report. */
const isAbort = (e: unknown): boolean => (e as { name?: unknown } | null)?.name === 'AbortError';

export class SceneFiles {
  private handle: FileHandle | undefined;
  fileName = 'scene.inbetween.json';

  /** After New or opening a file: the next Save asks where to write again. */
  forget(): void {
    this.handle = undefined;
  }

  /**
   * Save: to the file chosen before when the browser allows it, else a download. Undefined when
   * the user cancelled the picker; other failures reject.
   */
  async save(doc: SceneDocument, saveAs = false): Promise<Saved | undefined> {
    const w = window as unknown as PickerWindow;
    if (w.showSaveFilePicker && (saveAs || !this.handle)) {
      try {
        this.handle = await w.showSaveFilePicker({ suggestedName: this.fileName, types: PICKER_TYPES });
      } catch (e) {
        if (isAbort(e)) return undefined;
        throw e;
      }
    }
    const { blob, oversized } = await sceneFileBlob(doc);
    if (this.handle) {
      const out = await this.handle.createWritable();
      try {
        await out.write(blob);
        await out.close();
      } catch (e) {
        // The file keeps what it had (the browser writes to a swap file until close): discard that
        // half-written copy and the lock on the file, then say what failed.
        await out.abort?.(e).catch(() => {});
        throw e;
      }
      this.fileName = this.handle.name;
    } else download(blob, this.fileName);
    return { name: this.fileName, oversized };
  }

  /** Open: asks for a file (undefined when the user cancels). */
  pick(): Promise<File | undefined> {
    return chooseFiles('.json,application/json').then((files) => files?.[0]);
  }
}

/** Offers data as a download under `name`: every download of the app (scene files and exports) goes through here. */
export function download(data: string | Blob, name: string, type = 'application/json'): void {
  const url = URL.createObjectURL(typeof data === 'string' ? new Blob([data], { type }) : data);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.click();
  // Revoked later, not at once: some browsers start reading the download after click() returns,
  // and a large export (a video) can take a while to be read.
  setTimeout(() => URL.revokeObjectURL(url), 60_000);
}
