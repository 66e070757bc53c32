// What the view draws for direct manipulation around the current key: the ends of its tangent
// handle (grab them to change the tangent length), its local axes (the key's orientation), and
// the hover highlights for an object or a marker under the pointer.
import {
  BackSide, BufferAttribute, BufferGeometry, Float32BufferAttribute, LineBasicMaterial, LineSegments, Mesh,
  MeshBasicMaterial, Points, PointsMaterial, type Object3D, type Vector3,
} from 'three';
import { HOVER_COLOR, TANGENT_COLOR } from './colors.ts';

/** Length of the drawn local axes, in world units (a bit more than an object). */
const AXIS_LENGTH = 2.6;

export class KeyHandles {
  readonly tangentEnds: Points;
  readonly hoverPoint: Points;
  readonly localAxes: LineSegments;
  readonly hoverOutline: Mesh;

  constructor() {
    const ends = new BufferGeometry();
    ends.setAttribute('position', new BufferAttribute(new Float32Array(6), 3));
    this.tangentEnds = new Points(ends, new PointsMaterial({ color: TANGENT_COLOR, size: 9, sizeAttenuation: false, depthTest: false }));
    this.tangentEnds.name = 'tangent-ends';
    this.tangentEnds.renderOrder = 4;

    const hover = new BufferGeometry();
    hover.setAttribute('position', new BufferAttribute(new Float32Array(3), 3));
    this.hoverPoint = new Points(hover, new PointsMaterial({ color: HOVER_COLOR, size: 16, sizeAttenuation: false, depthTest: false, transparent: true, opacity: 0.8 }));
    this.hoverPoint.name = 'hover-marker';
    this.hoverPoint.renderOrder = 2;

    const axes = new BufferGeometry();
    axes.setAttribute('position', new Float32BufferAttribute(
      [0, 0, 0, AXIS_LENGTH, 0, 0, 0, 0, 0, 0, AXIS_LENGTH, 0, 0, 0, 0, 0, 0, AXIS_LENGTH], 3));
    axes.setAttribute('color', new Float32BufferAttribute(
      [1, 0.25, 0.25, 1, 0.25, 0.25, 0.3, 0.95, 0.35, 0.3, 0.95, 0.35, 0.3, 0.5, 1, 0.3, 0.5, 1], 3));
    this.localAxes = new LineSegments(axes, new LineBasicMaterial({ vertexColors: true, depthTest: false }));
    this.localAxes.name = 'local-axes';
    this.localAxes.renderOrder = 3;

    this.hoverOutline = new Mesh(undefined, new MeshBasicMaterial({ color: HOVER_COLOR, side: BackSide, transparent: true, opacity: 0.7 }));
    this.hoverOutline.scale.setScalar(1.12);
    this.hoverOutline.name = 'hover-outline';

    for (const o of this.all) {
      o.visible = false;
      o.frustumCulled = false;
    }
  }

  get all(): Object3D[] {
    return [this.tangentEnds, this.hoverPoint, this.localAxes, this.hoverOutline];
  }

  /** Shows the tangent handle's two ends, or hides them (no tangent). */
  showTangentEnds(ends: { plus: Vector3; minus: Vector3 } | undefined): void {
    this.tangentEnds.visible = !!ends;
    if (!ends) return;
    const a = this.tangentEnds.geometry.getAttribute('position') as BufferAttribute;
    a.setXYZ(0, ends.plus.x, ends.plus.y, ends.plus.z);
    a.setXYZ(1, ends.minus.x, ends.minus.y, ends.minus.z);
    a.needsUpdate = true;
  }

  /** The key's local axes at its position, turned by its rotation (Euler XYZ, radians). */
  showLocalAxes(at: { x: number; y: number; z: number; rx: number; ry: number; rz: number } | undefined): void {
    this.localAxes.visible = !!at;
    if (!at) return;
    this.localAxes.position.set(at.x, at.y, at.z);
    this.localAxes.rotation.set(at.rx, at.ry, at.rz, 'XYZ');
  }

  showHoverPoint(p: { x: number; y: number; z: number } | undefined): void {
    this.hoverPoint.visible = !!p;
    if (!p) return;
    const a = this.hoverPoint.geometry.getAttribute('position') as BufferAttribute;
    a.setXYZ(0, p.x, p.y, p.z);
    a.needsUpdate = true;
  }
}
