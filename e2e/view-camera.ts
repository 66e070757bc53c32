// The page's 3D-view camera rebuilt as a three.js camera in the test process, so tests can work
// out where a world point is drawn (window.inbetween.getCamera() and the view's box).
import type { Page } from 'playwright-core';
import { PerspectiveCamera, Vector3 } from 'three';

export interface ViewBox { x: number; y: number; width: number; height: number }

export async function viewCamera(p: Page): Promise<{ camera: PerspectiveCamera; box: ViewBox }> {
  const box = await p.getByRole('application', { name: '3D view' }).boundingBox();
  if (!box) throw new Error('no view');
  const c = await p.evaluate(() => window.inbetween.getCamera());
  const camera = new PerspectiveCamera(c.fov, box.width / box.height, c.near, c.far);
  camera.position.fromArray(c.position);
  camera.lookAt(new Vector3().fromArray(c.target));
  camera.updateMatrixWorld();
  return { camera, box };
}

/** Page coordinates (CSS px) of a world point in the view as the page's camera sees it now. */
export async function toScreen(p: Page, point: readonly number[]): Promise<[number, number]> {
  const { camera, box } = await viewCamera(p);
  const at = new Vector3(point[0], point[1], point[2]).project(camera);
  return [box.x + ((at.x + 1) / 2) * box.width, box.y + ((1 - at.y) / 2) * box.height];
}
