// Orthographic view (numpad 5, as in Blender). The perspective camera stays the one that
// OrbitControls, the camera keys and framing move; the orthographic camera copies its direction
// and shows, at the orbit target, the same height the perspective camera sees there, so switching
// keeps the picture's scale at the point looked at, and zooming (a dolly of the perspective
// camera) zooms the orthographic view too.
import type { OrthographicCamera, PerspectiveCamera, Vector3 } from 'three';

/**
 * How far behind the camera the orthographic view still shows things (its near plane is there,
 * as nothing is "behind" an orthographic eye). The camera itself stays where the perspective one
 * is, so the gizmo turns at the same rate. Picking starts its rays this far back (view-gestures.ts),
 * where one pixel spans nearly the same angle at every depth of the scene.
 */
export const ORTHO_BACK = 10000;

export function syncOrthographic(ortho: OrthographicCamera, from: PerspectiveCamera, target: Vector3): void {
  const halfHeight = from.position.distanceTo(target) * Math.tan((from.fov * Math.PI) / 360);
  ortho.top = halfHeight;
  ortho.bottom = -halfHeight;
  ortho.right = halfHeight * from.aspect;
  ortho.left = -ortho.right;
  ortho.near = -ORTHO_BACK;
  ortho.far = from.far;
  ortho.position.copy(from.position);
  ortho.quaternion.copy(from.quaternion);
  ortho.updateProjectionMatrix();
  ortho.updateMatrixWorld();
}
