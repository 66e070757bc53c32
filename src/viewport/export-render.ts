// What an exported picture (video frame, PNG) shows: the scene's objects and lights, and the grid,
// axes and axis letters only when the scene asks for them (version 2's `exportHelpers`, off by
// default: a render is the animation, not the editor). Editing helpers (paths, key markers,
// gizmo, selection outline) never appear. The three.js side of io's exports lives here, so io
// itself imports no three.js (a lint rule).
import { PerspectiveCamera, WebGLRenderer, type Object3D } from 'three';
import type { Viewport } from './viewport.ts';

export function withoutHelpers(viewport: Viewport, showGridAndAxes: boolean, draw: () => void): void {
  const keep = new Set<Object3D>(viewport.instanceMeshes);
  const hidden: Object3D[] = [];
  for (const child of viewport.scene.children) {
    const light = (child as { isLight?: boolean }).isLight === true;
    if (child.visible && !light && !keep.has(child) && !(showGridAndAxes && child.name === 'grid-axes')) {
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

export interface ExportRenderer {
  /** Draws the view's scene, as it is posed now, from the export camera; helpers as above. */
  draw(showGridAndAxes: boolean): void;
  dispose(): void;
}

/**
 * A renderer of its own on `canvas` (its size is the picture's), with a copy of the view's camera
 * at the canvas' aspect: the live view's renderer and camera are left as they are.
 */
export function createExportRenderer(viewport: Viewport, canvas: HTMLCanvasElement, background: string, keepDrawingBuffer: boolean): ExportRenderer {
  const renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: keepDrawingBuffer });
  renderer.setPixelRatio(1);
  renderer.setSize(canvas.width, canvas.height, false);
  renderer.setClearColor(background);
  const camera = new PerspectiveCamera();
  camera.copy(viewport.camera);
  camera.aspect = canvas.width / canvas.height;
  camera.updateProjectionMatrix();
  return {
    draw: (showGridAndAxes) => withoutHelpers(viewport, showGridAndAxes, () => renderer.render(viewport.scene, camera)),
    dispose: () => {
      renderer.dispose();
      renderer.forceContextLoss();
    },
  };
}
