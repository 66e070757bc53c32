// File ▸ Export ▸ Video…: format, size and camera (the frame rate is the scene's fps, set in File ▸
// Scene settings…), then a progress bar with frames done, time left and Cancel. The export itself
// is io/video; this only asks and reports.
import type { VideoFormat } from '../io/video/export-video.ts';
import type { ExportSize } from '../viewport/view-session.ts';
import { h } from './dom.ts';

export interface VideoRequest {
  readonly format: VideoFormat;
  readonly width: number;
  readonly height: number;
  /** The id of the scene camera the frames are seen through; undefined: the current view. */
  readonly camera: string | undefined;
}

/** A camera object of the scene, as the Camera choice lists it. */
export interface CameraChoice {
  readonly id: string;
  readonly name: string;
}

/**
 * The camera chosen last, for the next time the dialog opens (this page's session; not in the
 * file). A scene without that camera (another file, the camera deleted) starts on the current view.
 */
let rememberedCamera: string | undefined;

/**
 * Where the chosen size is kept: the editor's session (EditorApi), for the next time the dialog
 * opens and because Look through camera letterboxes at its aspect ratio and the view draws the
 * cameras' frustums with it. A size is kept as soon as it is chosen or typed (whole, 16 to 4096).
 */
export interface SizeSetting {
  readonly exportSize: ExportSize;
  setExportSize(width: number, height: number): void;
}

export type RunVideo = (request: VideoRequest, onProgress: (done: number, total: number) => void, signal: AbortSignal) => Promise<void>;

const SIZES: Record<string, [number, number]> = { '720p': [1280, 720], '1080p': [1920, 1080] };

const isSide = (v: number) => Number.isInteger(v) && v >= 16 && v <= 4096;

export function showVideoDialog(fps: number, run: RunVideo, cameras: readonly CameraChoice[], sizeSetting: SizeSetting): HTMLDialogElement {
  const label = (text: string, control: HTMLElement) => h('label', { class: 'video-row' }, h('span', {}, text), control);
  const format = h('select', { 'aria-label': 'Format' },
    h('option', { value: 'mp4' }, 'MP4 (H.264)'), h('option', { value: 'webm' }, 'WebM (VP9)'), h('option', { value: 'avi' }, 'AVI (Motion JPEG)'));
  const size = h('select', { 'aria-label': 'Size' },
    h('option', { value: '720p' }, '1280 × 720 (720p)'), h('option', { value: '1080p' }, '1920 × 1080 (1080p)'), h('option', { value: 'custom' }, 'Custom'));
  const kept = sizeSetting.exportSize;
  const preset = Object.keys(SIZES).find((k) => SIZES[k]![0] === kept.width && SIZES[k]![1] === kept.height);
  size.value = preset ?? 'custom';
  const width = h('input', { type: 'number', min: 16, max: 4096, step: 2, value: kept.width, 'aria-label': 'Width', disabled: preset !== undefined });
  const height = h('input', { type: 'number', min: 16, max: 4096, step: 2, value: kept.height, 'aria-label': 'Height', disabled: preset !== undefined });
  const camera = h('select', { 'aria-label': 'Camera' },
    h('option', { value: '' }, 'Current view'), ...cameras.map((c) => h('option', { value: c.id }, c.name)));
  if (cameras.some((c) => c.id === rememberedCamera)) camera.value = rememberedCamera!;
  camera.addEventListener('change', () => { rememberedCamera = camera.value === '' ? undefined : camera.value; });
  const rate = h('p', { class: 'video-note' }, `${fps} frames per second, the scene's (File ▸ Scene settings…)`);
  const progress = h('progress', { max: 1, value: 0, 'aria-label': 'Export progress' });
  const status = h('p', { role: 'status', class: 'video-status' }, '');
  const start = h('button', { type: 'button' }, 'Export');
  const cancel = h('button', { type: 'button' }, 'Cancel');
  const dialog = h('dialog', { class: 'dialog video-dialog', 'aria-label': 'Export video' },
    h('header', { class: 'dialog-head' }, h('h2', {}, 'Export video')),
    h('div', { class: 'dialog-body' },
      label('Format', format), label('Size', size), label('Width', width), label('Height', height), label('Camera', camera), rate,
      progress, status, h('div', { class: 'video-buttons' }, start, cancel)));

  const keep = () => {
    const [w, hgt] = [Number(width.value), Number(height.value)];
    if (isSide(w) && isSide(hgt)) sizeSetting.setExportSize(w, hgt);
  };
  size.addEventListener('change', () => {
    const chosen = SIZES[size.value];
    width.disabled = height.disabled = chosen !== undefined;
    if (chosen) [width.value, height.value] = [String(chosen[0]), String(chosen[1])];
    keep();
  });
  width.addEventListener('input', keep);
  height.addEventListener('input', keep);

  let controller: AbortController | undefined;
  cancel.addEventListener('click', () => {
    if (controller) controller.abort();
    else dialog.close();
  });
  start.addEventListener('click', () => {
    const request: VideoRequest = {
      format: format.value as VideoFormat, width: Number(width.value), height: Number(height.value), camera: camera.value === '' ? undefined : camera.value,
    };
    if (![request.width, request.height].every(isSide)) {
      status.textContent = 'Width and height must be whole numbers from 16 to 4096.';
      return;
    }
    controller = new AbortController();
    start.disabled = true;
    cancel.textContent = 'Cancel';
    const began = performance.now();
    status.textContent = 'Starting…';
    run(request, (done, total) => {
      progress.max = total;
      progress.value = done;
      const perFrame = (performance.now() - began) / done;
      status.textContent = `${done} / ${total} frames, ${Math.ceil((perFrame * (total - done)) / 1000)} s left`;
    }, controller.signal).then(() => {
      status.textContent = `Done: ${progress.value} frames in ${((performance.now() - began) / 1000).toFixed(1)} s.`;
    }, (e: unknown) => {
      status.textContent = (e as { name?: string }).name === 'AbortError' ? 'Cancelled.' : `Export failed: ${e instanceof Error ? e.message : String(e)}`;
    }).finally(() => {
      controller = undefined;
      start.disabled = false;
      // Nothing is running any more, so the button no longer cancels anything: it closes.
      cancel.textContent = 'Close';
    });
  });
  dialog.addEventListener('close', () => { controller?.abort(); dialog.remove(); });
  dialog.addEventListener('keydown', (e) => e.stopPropagation());
  document.body.append(dialog);
  dialog.showModal();
  return dialog;
}
