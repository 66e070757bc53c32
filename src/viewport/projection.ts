// Orthographic view (numpad 5, as in Blender). The perspective camera stays the one that
// OrbitControls, the camera keys and framing move; the orthographic camera copies its direction
// and shows, at the orbit target, the same height the perspective camera sees there, so switching
// keeps the picture's scale at the point looked at, and zooming (a dolly of the perspective
// camera) zooms the orthographic view too.
import { Vector3, type OrthographicCamera, type PerspectiveCamera } from 'three';

/**
 * How far behind the target the orthographic camera sits: far enough that nothing in front of or
 * beside the perspective camera is clipped. Picking treats an orthographic ray as a ray from this
 * far away (view-gestures.ts), where a pixel spans the same angle everywhere in the scene.
 */
export const ORTHO_BACK = 2000;

const forward = new Vector3();

export function syncOrthographic(ortho: OrthographicCamera, from: PerspectiveCamera, target: Vector3): void {
  const halfHeight = from.position.distanceTo(target) * Math.tan((from.fov * Math.PI) / 360);
  ortho.top = halfHeight;
  ortho.bottom = -halfHeight;
  ortho.right = halfHeight * from.aspect;
  ortho.left = -ortho.right;
  ortho.near = 0.1;
  ortho.far = ORTHO_BACK + from.far;
  from.getWorldDirection(forward);
  ortho.position.copy(target).addScaledVector(forward, -ORTHO_BACK);
  ortho.quaternion.copy(from.quaternion);
  ortho.updateProjectionMatrix();
  ortho.updateMatrixWorld();
}
