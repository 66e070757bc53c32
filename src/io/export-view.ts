// What an exported picture (video frame, PNG) shows: the scene's objects and lights, and the grid,
// axes and axis letters only when the scene asks for them (version 2's `exportHelpers`, off by
// default: a render is the animation, not the editor). Editing helpers (paths, key markers,
// gizmo, selection outline) never appear.
import type { Object3D } from 'three';
import type { Viewport } from '../viewport/viewport.ts';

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
