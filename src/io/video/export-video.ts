// Video export: frames rendered offline at exactly t = i / fps, i = 0 … ceil(D · fps), with the
// viewport's scene and current camera into a canvas of the export size (its own WebGL renderer,
// so the on-screen view keeps its size). MP4/H.264 and WebM/VP9 are encoded by mediabunny
// (WebCodecs); AVI/MJPEG by our RIFF writer from the canvas' JPEG images. Editing helpers (paths,
// key markers, gizmo, selection outline) are hidden in the frames; grid and axes stay.
import { BufferTarget, CanvasSource, Mp4OutputFormat, Output, QUALITY_HIGH, WebMOutputFormat, canEncodeVideo } from 'mediabunny';
import { PerspectiveCamera, WebGLRenderer, type Object3D } from 'three';
import type { SceneDocument } from '../../core/model/types.ts';
import { POSE_STRIDE, SceneMotion } from '../../core/motion/index.ts';
import { BACKGROUND_COLOR } from '../../viewport/colors.ts';
import type { Viewport } from '../../viewport/viewport.ts';
import { sampleCount } from '../gltf/scene-gltf.ts';
import { AviMjpegWriter } from './avi.ts';

export type VideoFormat = 'mp4' | 'webm' | 'avi';

export const VIDEO_MIME: Readonly<Record<VideoFormat, string>> = { mp4: 'video/mp4', webm: 'video/webm', avi: 'video/x-msvideo' };

export interface VideoExportOptions {
  readonly format: VideoFormat;
  readonly width: number;
  readonly height: number;
  readonly fps: number;
  readonly signal?: AbortSignal;
  /** Only these frames of the whole sequence (default: all). */
  readonly frames?: FrameRange;
  /** After each frame: frames done and in all. */
  readonly onProgress?: (done: number, total: number) => void;
}

export function videoFrameCount(durationSec: number, fps: number): number {
  return sampleCount(durationSec, fps);
}

/** Whether this browser can encode the format (AVI needs only JPEG from the canvas). */
export async function canExport(format: VideoFormat, width: number, height: number): Promise<boolean> {
  if (format === 'avi') return true;
  return canEncodeVideo(format === 'mp4' ? 'avc' : 'vp9', { width, height });
}

/** The scene's own objects, lights, grid and axes are drawn; every other child is hidden. */
function withoutHelpers(viewport: Viewport, draw: () => void): void {
  const keep = new Set<Object3D>(viewport.instanceMeshes);
  const hidden: Object3D[] = [];
  for (const child of viewport.scene.children) {
    const light = (child as { isLight?: boolean }).isLight === true;
    if (child.visible && !light && !keep.has(child) && child.name !== 'grid-axes') {
      child.visible = false;
      hidden.push(child);
    }
  }
  try {
    draw();
  } finally {
    for (const child of hidden) child.visible = true;
  }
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
 * reads PNG images off the canvas). `keepDrawingBuffer` is for readers that take the image after
 * the drawing task (toBlob).
 */
export function createFrameRenderer(doc: SceneDocument, viewport: Viewport, size: { width: number; height: number; fps: number }, keepDrawingBuffer: boolean): FrameRenderer {
  // H.264 and VP9 in 4:2:0 need even sizes.
  const width = Math.max(2, Math.round(size.width / 2) * 2);
  const height = Math.max(2, Math.round(size.height / 2) * 2);
  const motion = new SceneMotion(doc.objects);
  const poses = new Float32Array(Math.max(1, doc.objects.length) * POSE_STRIDE);

  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: keepDrawingBuffer });
  renderer.setPixelRatio(1);
  renderer.setSize(width, height, false);
  renderer.setClearColor(BACKGROUND_COLOR);
  const camera = new PerspectiveCamera();
  camera.copy(viewport.camera);
  camera.aspect = width / height;
  camera.updateProjectionMatrix();
  return {
    canvas,
    total: videoFrameCount(motion.durationSec, size.fps),
    render: (i) => {
      motion.evaluate(i / size.fps, poses);
      viewport.setPoses(poses);
      withoutHelpers(viewport, () => renderer.render(viewport.scene, camera));
    },
    dispose: () => {
      renderer.dispose();
      renderer.forceContextLoss();
    },
  };
}

export async function exportVideo(doc: SceneDocument, viewport: Viewport, options: VideoExportOptions): Promise<Blob> {
  const { format, fps, signal } = options;
  // The encoders take the frame in the task that drew it (VideoFrame from the canvas); only the
  // AVI path reads the canvas later (toBlob), so only it keeps the drawing buffer.
  const frames = createFrameRenderer(doc, viewport, options, format === 'avi');
  const { canvas } = frames;
  const first = options.frames?.first ?? 0;
  const last = options.frames?.last ?? frames.total - 1;
  const total = last - first + 1;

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
        await source.add(i / fps, 1 / fps);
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
