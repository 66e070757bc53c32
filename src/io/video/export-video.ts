// Video export: frames rendered offline at exactly t = i / fps, i = 0 … ceil(D · fps) (the shared
// FrameSampler; more than LIMITS.maxFrames frames are refused), with the viewport's scene and
// current camera into a canvas of the export size (its own WebGL renderer, so the on-screen view
// keeps its size). MP4/H.264 and WebM/VP9 are encoded by mediabunny
// (WebCodecs); AVI/MJPEG by our RIFF writer from the canvas' JPEG images. Editing helpers (paths,
// key markers, gizmo, selection outline) are hidden in the frames; grid and axes only when the
// scene's `exportHelpers` asks for them (io/export-view.ts). The frame rate is the scene's fps.
import { BufferTarget, CanvasSource, Mp4OutputFormat, Output, QUALITY_HIGH, WebMOutputFormat, canEncodeVideo } from 'mediabunny';
import { PerspectiveCamera, WebGLRenderer } from 'three';
import { DEFAULTS } from '../../core/model/schema.ts';
import type { SceneDocument } from '../../core/model/types.ts';
import { FrameSampler, LOOK_STRIDE, POSE_STRIDE, SceneMotion, planFrames } from '../../core/motion/index.ts';
import type { Viewport } from '../../viewport/viewport.ts';
import { withoutHelpers } from '../export-view.ts';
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

export async function exportVideo(doc: SceneDocument, viewport: Viewport, options: VideoExportOptions): Promise<Blob> {
  const { format, signal } = options;
  const fps = options.fps ?? doc.fps;
  const showHelpers = doc.exportHelpers ?? DEFAULTS.exportHelpers;
  // H.264 and VP9 in 4:2:0 need even sizes.
  const width = Math.max(2, Math.round(options.width / 2) * 2);
  const height = Math.max(2, Math.round(options.height / 2) * 2);
  const motion = new SceneMotion(doc.objects);
  // Refused before a renderer or encoder exists: nothing to clean up, nothing downloaded.
  const plan = planFrames(motion.durationSec, fps);
  if (!plan.ok) throw new VideoExportRefused(plan.message);
  const total = plan.frames;
  const poses = new Float32Array(Math.max(1, doc.objects.length) * POSE_STRIDE);
  const frames = new FrameSampler(motion, fps, total, poses);
  // Scale and colour (version 2) only where a key sets them, as in the view.
  const looks = motion.hasLooks ? new Float32Array(doc.objects.length * LOOK_STRIDE) : undefined;

  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  // The encoders take the frame in the task that drew it (VideoFrame from the canvas); only the
  // AVI path reads the canvas later (toBlob), so only it keeps the drawing buffer.
  const renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: format === 'avi' });
  renderer.setPixelRatio(1);
  renderer.setSize(width, height, false);
  renderer.setClearColor(doc.background ?? DEFAULTS.background);
  const camera = new PerspectiveCamera();
  camera.copy(viewport.camera);
  camera.aspect = width / height;
  camera.updateProjectionMatrix();

  /** Evaluates and draws the next frame; false after the last. */
  const renderNext = (): boolean => {
    if (!frames.next()) return false;
    if (looks) motion.evaluateLooks(frames.timeSec, looks);
    viewport.setPoses(poses, looks);
    withoutHelpers(viewport, showHelpers, () => renderer.render(viewport.scene, camera));
    return true;
  };

  try {
    if (format === 'avi') {
      const avi = new AviMjpegWriter(width, height, fps);
      while (!signal?.aborted && renderNext()) {
        avi.add(await canvasJpeg(canvas));
        options.onProgress?.(frames.frame + 1, total);
      }
      if (signal?.aborted) throw abortError();
      return new Blob(avi.parts() as BlobPart[], { type: VIDEO_MIME.avi });
    }
    const target = new BufferTarget();
    const output = new Output({ format: format === 'mp4' ? new Mp4OutputFormat({ fastStart: 'in-memory' }) : new WebMOutputFormat(), target });
    const source = new CanvasSource(canvas, { codec: format === 'mp4' ? 'avc' : 'vp9', bitrate: QUALITY_HIGH });
    output.addVideoTrack(source, { frameRate: fps });
    await output.start();
    try {
      while (!signal?.aborted && renderNext()) {
        await source.add(frames.timeSec, 1 / fps);
        options.onProgress?.(frames.frame + 1, total);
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
    renderer.dispose();
    renderer.forceContextLoss();
  }
}
