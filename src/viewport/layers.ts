// What a picture shows is chosen by three.js layers, not by names: the live view's camera sees
// layer 0, where every object is; an export's camera sees only the layers below. The scene's
// objects and lights opt in, so a helper added later (a marker, a gizmo, a camera's frustum) stays
// out of exported pictures without anyone listing it.
import type { Object3D } from 'three';

/** The scene's objects and the lights: in every exported picture. */
export const EXPORT_LAYER = 1;
/** Grid, axes and their letters: in an exported picture only when the scene's `exportHelpers` asks. */
export const EXPORT_HELPERS_LAYER = 2;

/** Puts `object` and everything under it on `layer` as well (three's layers are per object, not inherited). */
export function alsoOnLayer(object: Object3D, layer: number): void {
  object.traverse((o) => o.layers.enable(layer));
}
