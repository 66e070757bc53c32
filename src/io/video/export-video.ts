// Video export: frames rendered offline at exactly t = i / fps, i = 0 … ceil(D · fps) (the shared
// frame rule of core/motion/frames.ts; more than LIMITS.maxFrames frames are refused), off the
// screen (viewport/offscreen.ts): the view's scene and the motion the editor already prepared,
// from the view's camera as it was when the export began, into a canvas of the export size. The
// on-screen view keeps its size, camera, poses and helpers throughout. MP4/H.264 and WebM/VP9 are
// encoded by mediabunny (WebCodecs); AVI/MJPEG by our RIFF writer from the canvas' JPEG images.
// Editing helpers never appear; grid and axes only when the scene's `exportHelpers` asks for them.
// The frame rate is the scene's fps.
import { BufferTarget, CanvasSource, Mp4OutputFormat, Output, QUALITY_HIGH, WebMOutputFormat, canEncodeVideo } from 'mediabunny';
import { DEFAULTS, LIMITS } from '../../core/model/schema.ts';
import type { SceneDocument } from '../../core/model/types.ts';
import { frameCount, frameTimeSec, planFrames } from '../../core/motion/index.ts';
import { cameraViewAt, type ExportCamera } from '../../viewport/scene-camera.ts';
import type { Viewport } from '../../viewport/viewport.ts';
import { AviMjpegWriter } from './avi.ts';

export type VideoFormat = 'mp4' | 'webm' | 'avi';

export const VIDEO_MIME: Readonly<Record<VideoFormat, string>> = { mp4: 'video/mp4', webm: 'video/webm', avi: 'video/x-msvideo' };

export interface VideoExportOptions {
  readonly format: VideoFormat;
  readonly width: number;
  readonly height: number;
  /** Frames per second; the scene's fps when left out (the one source, File ▸ Scene settings…). */
  readonly fps?: number;
  readonly signal?: AbortSignal;
  /** Only these frames of the whole sequence (default: all); `inbetween render --frames`. */
  readonly frames?: FrameRange;
  /**
   * The camera the frames are drawn from: a fixed view (the view's camera when the export begins
   * if left out) or, for a camera object of the scene, its view at each frame's time (scene-camera.ts).
   */
  readonly camera?: ExportCamera;
  /** After each frame: frames done and in all. */
  readonly onProgress?: (done: number, total: number) => void;
}

/** A video that may not be made (more frames than LIMITS.maxFrames); the dialog shows its message. */
export class VideoExportRefused extends Error {
  override readonly name = 'VideoExportRefused';
}

/** Whether this browser can encode the format (AVI needs only JPEG from the canvas). */
export async function canExport(format: VideoFormat, width: number, height: number): Promise<boolean> {
  if (format === 'avi') return true;
  return canEncodeVideo(format === 'mp4' ? 'avc' : 'vp9', { width, height });
}

function abortError(): Error {
  return new DOMException('Export cancelled', 'AbortError');
}

function canvasJpeg(canvas: HTMLCanvasElement): Promise<Uint8Array> {
  return new Promise((resolve, reject) => {
    canvas.toBlob((blob) => {
      if (!blob) return reject(new Error('the canvas gave no JPEG image'));
      blob.arrayBuffer().then((b) => resolve(new Uint8Array(b)), reject);
    }, 'image/jpeg', 0.9);
  });
}

/** Frames `first` … `last` (inclusive) of the whole sequence; frame i is still at t = i / fps. */
export interface FrameRange {
  readonly first: number;
  readonly last: number;
}

/** One export-sized canvas that draws frame i of the scene as the video export does. */
export interface FrameRenderer {
  readonly canvas: HTMLCanvasElement;
  /** Frames in the whole sequence, i = 0 … total − 1. */
  readonly total: number;
  render(i: number): void;
  dispose(): void;
}

/**
 * The export's drawing, shared by File ▸ Export ▸ Video… and `inbetween render` (which also
 * reads PNG images off the canvas). `doc` gives the background and `exportHelpers`; the motion is
 * the view's (the editor's, set with setScene), not prepared again. `camera` defaults to the
 * view's camera now; a scene camera gives its view at each frame's time. `keepDrawingBuffer` is for readers that take the image after the drawing
 * task (toBlob).
 */
export function createFrameRenderer(
  doc: SceneDocument, viewport: Viewport, size: { width: number; height: number; fps: number }, keepDrawingBuffer: boolean,
  camera: ExportCamera = viewport.cameraView,
): FrameRenderer {
  // H.264 and VP9 in 4:2:0 need even sizes.
  const width = Math.max(2, Math.round(size.width / 2) * 2);
  const height = Math.max(2, Math.round(size.height / 2) * 2);
  const offscreen = viewport.offscreen({
    width, height, background: doc.background ?? DEFAULTS.background, showGridAndAxes: doc.exportHelpers ?? DEFAULTS.exportHelpers, keepDrawingBuffer,
  });
  return {
    canvas: offscreen.canvas,
    total: frameCount(offscreen.motion.durationSec, size.fps),
    render: (i) => {
      const t = frameTimeSec(i, size.fps);
      offscreen.render(cameraViewAt(camera, t), t);
    },
    dispose: () => offscreen.dispose(),
  };
}

export async function exportVideo(doc: SceneDocument, viewport: Viewport, options: VideoExportOptions): Promise<Blob> {
  const { format, signal } = options;
  const fps = options.fps ?? doc.fps;
  // Refused before a renderer or encoder exists: nothing to clean up, nothing downloaded. A part
  // (`render --frames`) is held to the cap by its own frame count, so a long scene can be split.
  let first = 0, last: number;
  if (options.frames) {
    ({ first, last } = options.frames);
    const count = last - first + 1;
    if (count > LIMITS.maxFrames) {
      throw new VideoExportRefused(`the part would have ${count.toLocaleString('en-US')} frames; the limit is ${LIMITS.maxFrames.toLocaleString('en-US')} frames per export: split it into smaller parts`);
    }
  } else {
    const plan = planFrames(viewport.motionDurationSec, fps);
    if (!plan.ok) throw new VideoExportRefused(plan.message);
    last = plan.frames - 1;
  }
  const total = last - first + 1;
  // The encoders take the frame in the task that drew it (VideoFrame from the canvas); only the
  // AVI path reads the canvas later (toBlob), so only it keeps the drawing buffer.
  const frames = createFrameRenderer(doc, viewport, { width: options.width, height: options.height, fps }, format === 'avi', options.camera);
  const { canvas } = frames;

  try {
    if (format === 'avi') {
      const avi = new AviMjpegWriter(canvas.width, canvas.height, fps);
      for (let i = first; i <= last; i++) {
        if (signal?.aborted) throw abortError();
        frames.render(i);
        avi.add(await canvasJpeg(canvas));
        options.onProgress?.(i - first + 1, total);
      }
      return new Blob(avi.parts() as BlobPart[], { type: VIDEO_MIME.avi });
    }
    const target = new BufferTarget();
    const output = new Output({ format: format === 'mp4' ? new Mp4OutputFormat({ fastStart: 'in-memory' }) : new WebMOutputFormat(), target });
    const source = new CanvasSource(canvas, { codec: format === 'mp4' ? 'avc' : 'vp9', bitrate: QUALITY_HIGH });
    output.addVideoTrack(source, { frameRate: fps });
    await output.start();
    try {
      for (let i = first; i <= last; i++) {
        if (signal?.aborted) throw abortError();
        frames.render(i);
        // A part keeps its frames' times in the scene (MP4 gets an edit list), so parts join
        // without retiming and the joined file's times are the single render's.
        await source.add(frameTimeSec(i, fps), 1 / fps);
        options.onProgress?.(i - first + 1, total);
      }
      if (signal?.aborted) throw abortError();
      await output.finalize();
    } catch (e) {
      if (output.state !== 'finalized' && output.state !== 'canceled') await output.cancel();
      throw e;
    }
    if (!target.buffer) throw new Error('the encoder gave no output');
    return new Blob([target.buffer], { type: VIDEO_MIME[format] });
  } finally {
    frames.dispose();
  }
}
