// Save and open: the scene file text through the browser's file picker or a download; Open only
// picks the file (scene-loader.ts reads it). Autosave lives in autosave.ts; the session around
// them in app/file-session.ts.
import { LIMITS } from '../core/model/schema.ts';
import { exceedsUtf8Bytes } from '../core/model/validate.ts';
import { serializeScene, toSceneJson } from '../core/model/write.ts';
import type { SceneDocument } from '../core/model/types.ts';

interface FileHandle {
  readonly name: string;
  createWritable(): Promise<{ write(data: string): Promise<void>; close(): Promise<void> }>;
}

interface PickerWindow {
  showSaveFilePicker?(options: unknown): Promise<FileHandle>;
}

const PICKER_TYPES = [{ description: 'Inbetween scene', accept: { 'application/json': ['.json'] } }];

/**
 * The file text: the readable form (write.ts), or compact JSON where that would pass the 64 MB a
 * scene file may have (100,000 objects of 2–8 keys take ~105 MB readable, ~58 MB compact), so
 * that what Save writes opens again. `oversized`: even compact it is over the limit.
 */
export function sceneFileText(doc: SceneDocument): { text: string; oversized: boolean } {
  const readable = serializeScene(doc);
  if (!exceedsUtf8Bytes(readable, LIMITS.maxFileBytes)) return { text: readable, oversized: false };
  const text = `${JSON.stringify(toSceneJson(doc))}\n`;
  return { text, oversized: exceedsUtf8Bytes(text, LIMITS.maxFileBytes) };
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
    const { text, oversized } = sceneFileText(doc);
    if (this.handle) {
      const out = await this.handle.createWritable();
      await out.write(text);
      await out.close();
      this.fileName = this.handle.name;
    } else download(text, this.fileName);
    return { name: this.fileName, oversized };
  }

  /**
   * Open: asks for a file (undefined when the user cancels). An <input type=file>, not
   * showOpenFilePicker: it works in every browser and in the browser tests' file chooser.
   */
  pick(): Promise<File | undefined> {
    return new Promise((resolve) => {
      const input = document.createElement('input');
      input.type = 'file';
      input.accept = '.json,application/json';
      input.addEventListener('change', () => resolve(input.files?.[0]));
      input.addEventListener('cancel', () => resolve(undefined));
      input.click();
    });
  }
}

export function download(text: string, name: string, type = 'application/json'): void {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}
