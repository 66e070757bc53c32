// The export page of `inbetween render`: the editor's own viewport and video export, without the
// editor. Frames are drawn by createFrameRenderer / exportVideo (src/io/video) off the screen from
// the view's scene and the motion prepared here once, so a frame rendered by the command is the
// frame File ▸ Export ▸ Video… gives for the same scene, size and home view.
import { parseScene } from '../core/model/validate.ts';
import { SceneMotion } from '../core/motion/index.ts';
import { canExport, createFrameRenderer, exportVideo } from '../io/video/export-video.ts';
import { sceneCameraAt, type ExportCamera } from '../viewport/scene-camera.ts';
import { Viewport } from '../viewport/viewport.ts';
import { FRAME_PATH, VIDEO_PATH, type RenderJob } from './job.ts';

/** Progress crosses to the command over the DevTools protocol: ten reports a second are plenty. */
function progressReporter(): (done: number, total: number) => Promise<void> {
  let last = -Infinity;
  return async (done, total) => {
    const now = performance.now();
    if (done < total && now - last < 100) return;
    last = now;
    await window.inbetweenProgress?.(done, total);
  };
}

async function send(path: string, body: Blob): Promise<void> {
  const response = await fetch(path, { method: 'POST', body });
  if (!response.ok) throw new Error(`the command refused ${path}: ${await response.text()}`);
}

function canvasPng(canvas: HTMLCanvasElement): Promise<Blob> {
  return new Promise((resolve, reject) => {
    canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error('the canvas gave no PNG image'))), 'image/png');
  });
}

async function renderPng(job: RenderJob, viewport: Viewport, camera: ExportCamera | undefined): Promise<void> {
  const doc = sceneOf(job);
  const frames = createFrameRenderer(doc, viewport, job, true, camera);
  try {
    const total = job.last - job.first + 1;
    // One frame is encoded and sent while the next one is drawn.
    const report = progressReporter();
    let previous: Promise<void> = Promise.resolve();
    for (let i = job.first; i <= job.last; i++) {
      frames.render(i);
      const png = await canvasPng(frames.canvas);
      await previous;
      previous = send(`${FRAME_PATH}${i}`, png);
      await report(i - job.first + 1, total);
    }
    await previous;
  } finally {
    frames.dispose();
  }
}

function sceneOf(job: RenderJob) {
  const parsed = parseScene(job.sceneJson);
  if (!parsed.ok) throw new Error(`the scene did not validate in the page: ${parsed.errors.map(String).join('; ')}`);
  return parsed.scene;
}

/** `--camera`: the camera object's view at each frame's time; the viewport's home view without it. */
function cameraOf(job: RenderJob, ids: readonly string[], motion: SceneMotion): ExportCamera | undefined {
  if (job.camera === undefined) return undefined;
  const index = ids.indexOf(job.camera);
  if (index < 0 || !motion.isCamera(index)) throw new Error(`the scene has no camera with id ${JSON.stringify(job.camera)}`);
  return sceneCameraAt(motion, index);
}

async function render(job: RenderJob): Promise<void> {
  const element = document.getElementById('view');
  if (!element) throw new Error('missing #view');
  const viewport = new Viewport(element);
  const doc = sceneOf(job);
  const motion = new SceneMotion(doc.objects);
  viewport.setScene(doc.objects, motion, true);
  const camera = cameraOf(job, doc.objects.map((o) => o.id), motion);
  if (job.format === 'png') return renderPng(job, viewport, camera);
  if (!(await canExport(job.format, job.width, job.height))) {
    throw new Error(`this Chromium cannot encode ${job.format} at ${job.width}×${job.height}`);
  }
  const report = progressReporter();
  const blob = await exportVideo(doc, viewport, {
    format: job.format, width: job.width, height: job.height, fps: job.fps,
    frames: { first: job.first, last: job.last }, camera,
    onProgress: (done, total) => void report(done, total),
  });
  await send(VIDEO_PATH, blob);
}

window.inbetweenRender = render;
