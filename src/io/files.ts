// Save and open: the scene file text through the browser's file picker or a download.
// (Autosave lives in autosave.ts; the session around them in app/file-session.ts.)
import { parseScene } from '../core/model/validate.ts';
import { serializeScene } from '../core/model/write.ts';
import type { SceneDocument } from '../core/model/types.ts';

interface FileHandle {
  readonly name: string;
  createWritable(): Promise<{ write(data: string): Promise<void>; close(): Promise<void> }>;
}

interface PickerWindow {
  showSaveFilePicker?(options: unknown): Promise<FileHandle>;
}

const PICKER_TYPES = [{ description: 'Inbetween scene', accept: { 'application/json': ['.json'] } }];

export type OpenResult =
  | { readonly ok: true; readonly doc: SceneDocument; readonly name: string }
  | { readonly ok: false; readonly errors: readonly string[]; readonly name: string }
  | undefined;

export class SceneFiles {
  private handle: FileHandle | undefined;
  fileName = 'scene.inbetween.json';

  /** After New or a dropped file: the next Save asks where to write again. */
  forget(): void {
    this.handle = undefined;
  }

  /** Save: to the file chosen before when the browser allows it, else a download. */
  async save(doc: SceneDocument, saveAs = false): Promise<string> {
    const text = serializeScene(doc);
    const w = window as unknown as PickerWindow;
    if (w.showSaveFilePicker && (saveAs || !this.handle)) {
      try {
        this.handle = await w.showSaveFilePicker({ suggestedName: this.fileName, types: PICKER_TYPES });
      } catch {
        return ''; // the user cancelled
      }
    }
    if (this.handle) {
      const out = await this.handle.createWritable();
      await out.write(text);
      await out.close();
      this.fileName = this.handle.name;
      return this.fileName;
    }
    download(text, this.fileName);
    return this.fileName;
  }

  /** Open: asks for a file and reads it completely, or reports every error (nothing half-loaded). */
  open(): Promise<OpenResult> {
    return new Promise((resolve) => {
      const input = document.createElement('input');
      input.type = 'file';
      input.accept = '.json,application/json';
      input.addEventListener('change', async () => {
        const file = input.files?.[0];
        if (!file) return resolve(undefined);
        resolve(readScene(await file.text(), file.name));
        this.handle = undefined;
        this.fileName = file.name;
      });
      input.addEventListener('cancel', () => resolve(undefined));
      input.click();
    });
  }
}

export function readScene(text: string, name: string): OpenResult {
  const r = parseScene(text);
  return r.ok ? { ok: true, doc: r.scene, name } : { ok: false, errors: r.errors.map((e) => e.toString()), name };
}

export function download(text: string, name: string, type = 'application/json'): void {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}
