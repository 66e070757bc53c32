// The 3D animation window: the only module besides its helpers that talks to three.js.
import {
  AmbientLight, BackSide, Color, DirectionalLight, HemisphereLight, Mesh, MeshBasicMaterial, Object3D,
  PerspectiveCamera, Raycaster, Scene, Vector2, WebGLRenderer, type BufferGeometry, type InstancedMesh,
} from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { TransformControls } from 'three/addons/controls/TransformControls.js';
import type { SceneObject, Vec3Tuple } from '../core/model/types.ts';
import { POSE_STRIDE, type SceneMotion } from '../core/motion/scene-motion.ts';
import { applyCameraKey, HOME_POSITION, HOME_TARGET } from './camera-keys.ts';
import { BACKGROUND_COLOR, SELECTION_COLOR } from './colors.ts';
import { createGridAndAxes } from './grid-axes.ts';
import { InstanceLayer, primitiveGeometry, TYPES } from './instances.ts';
import { OverlayLayer, type ShowKeyframes } from './overlays.ts';

export type ToolMode = 'translate' | 'rotate';

export interface GizmoEvents {
  /** A drag on the gizmo starts. */
  start(): void;
  /** The gizmo moved: the current key's new position and rotation (degrees). */
  change(position: Vec3Tuple, rotationDeg: Vec3Tuple): void;
  /** The drag ended. */
  end(): void;
}

const RAD = 180 / Math.PI;

export class Viewport {
  readonly renderer: WebGLRenderer;
  readonly camera = new PerspectiveCamera(45, 1, 0.1, 2000);
  readonly scene = new Scene();
  readonly controls: OrbitControls;
  private readonly instances: InstanceLayer;
  private readonly overlays = new OverlayLayer();
  private readonly selection: Mesh;
  private readonly selectionGeometries: BufferGeometry[];
  private readonly gizmo: TransformControls;
  private readonly gizmoTarget = new Object3D();
  private motion: SceneMotion | undefined;
  private objects: readonly SceneObject[] = [];
  private poses: Float32Array = new Float32Array(0);
  private selected = -1;
  private currentKey = 0;
  private show: ShowKeyframes = 'active';
  private dirty = true;
  private gizmoEnabled = true;
  private gizmoEvents: GizmoEvents | undefined;
  private readonly raycaster = new Raycaster();
  private readonly pointer = new Vector2();
  private downAt: { x: number; y: number } | undefined;
  /** Called with the object index when the user clicks an object in the view. */
  onPick: ((index: number) => void) | undefined;

  constructor(readonly element: HTMLElement) {
    this.renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.setClearColor(BACKGROUND_COLOR);
    this.renderer.domElement.className = 'viewport-canvas';
    element.appendChild(this.renderer.domElement);

    this.scene.background = new Color(BACKGROUND_COLOR);
    this.scene.add(new HemisphereLight(0xdfe8ff, 0x30343c, 1.6));
    this.scene.add(new AmbientLight(0xffffff, 0.25));
    const sun = new DirectionalLight(0xffffff, 1.8);
    sun.position.set(30, 60, 40);
    this.scene.add(sun);
    this.scene.add(createGridAndAxes());

    this.instances = new InstanceLayer((old, next) => {
      this.scene.remove(old);
      this.scene.add(next);
    });
    for (const mesh of this.instances.meshes) this.scene.add(mesh);
    const o = this.overlays;
    this.scene.add(o.paths, o.selectedPath, o.markers, o.currentKey, o.tangents);

    this.selectionGeometries = TYPES.map((t) => primitiveGeometry(t));
    this.selection = new Mesh(this.selectionGeometries[0], new MeshBasicMaterial({ color: SELECTION_COLOR, side: BackSide }));
    this.selection.scale.setScalar(1.18);
    this.selection.visible = false;
    this.selection.name = 'selection';
    this.scene.add(this.selection);

    this.camera.position.set(HOME_POSITION[0], HOME_POSITION[1], HOME_POSITION[2]);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(HOME_TARGET[0], HOME_TARGET[1], HOME_TARGET[2]);
    this.controls.update();
    this.controls.addEventListener('change', () => this.requestRender());

    this.gizmo = new TransformControls(this.camera, this.renderer.domElement);
    this.gizmo.setSize(0.8);
    this.scene.add(this.gizmoTarget);
    this.scene.add(this.gizmo.getHelper());
    this.gizmo.addEventListener('change', () => this.requestRender());
    this.gizmo.addEventListener('dragging-changed', (e) => {
      this.controls.enabled = !e.value;
      if (e.value) this.gizmoEvents?.start();
      else {
        this.gizmoEvents?.end();
        this.placeGizmo(); // back on the key, also after Escape cancelled the drag
      }
    });
    this.gizmo.addEventListener('objectChange', () => {
      const p = this.gizmoTarget.position;
      const r = this.gizmoTarget.rotation;
      this.gizmoEvents?.change([p.x, p.y, p.z], [r.x * RAD, r.y * RAD, r.z * RAD]);
    });

    element.tabIndex = 0;
    const canvas = this.renderer.domElement;
    canvas.addEventListener('pointerdown', (e) => {
      this.downAt = e.button === 0 && !this.gizmo.axis ? { x: e.clientX, y: e.clientY } : undefined;
    });
    canvas.addEventListener('pointerup', (e) => {
      const d = this.downAt;
      this.downAt = undefined;
      if (d && Math.hypot(e.clientX - d.x, e.clientY - d.y) < 4) this.pick(e.clientX, e.clientY);
    });
    new ResizeObserver(() => this.resize()).observe(element);
    this.resize();
  }

  onGizmo(events: GizmoEvents): void {
    this.gizmoEvents = events;
  }

  setToolMode(mode: ToolMode): void {
    this.gizmo.setMode(mode);
    this.requestRender();
  }

  /** Hides the gizmo (while playing) or shows it again. */
  setGizmoEnabled(on: boolean): void {
    this.gizmoEnabled = on;
    this.placeGizmo();
  }

  /**
   * After the document changed: re-lays out instances and re-samples the overlays. `changed`
   * lists the objects whose records changed when nothing was added, removed or retyped.
   */
  setScene(objects: readonly SceneObject[], motion: SceneMotion, structural: boolean, changed: readonly number[] = []): void {
    this.motion = motion;
    if (structural) this.instances.layout(objects);
    if (structural || !this.overlays.updatePaths(motion, changed)) this.overlays.rebuildPaths(motion);
    this.refreshSelection(objects);
  }

  setSelection(objects: readonly SceneObject[], index: number, key: number): void {
    this.selected = index;
    this.currentKey = key;
    this.refreshSelection(objects);
  }

  setShowKeyframes(show: ShowKeyframes): void {
    this.show = show;
    if (this.motion) this.overlays.rebuildKeys(this.motion, show, this.selected, this.currentKey);
    this.requestRender();
  }

  setWireframe(on: boolean): void {
    this.instances.setWireframe(on);
    this.requestRender();
  }

  /** Every frame while playing (or after an edit): poses into instances; no allocation. */
  setPoses(poses: Float32Array): void {
    this.poses = poses;
    this.instances.writePoses(poses);
    this.placeSelection();
    this.dirty = true;
  }

  /** The outline follows the selected object's pose. */
  private placeSelection(): void {
    const poses = this.poses;
    const i = this.selected;
    if (this.selection.visible && i >= 0 && (i + 1) * POSE_STRIDE <= poses.length) {
      const o = i * POSE_STRIDE;
      this.selection.position.set(poses[o] as number, poses[o + 1] as number, poses[o + 2] as number);
      this.selection.quaternion.set(poses[o + 3] as number, poses[o + 4] as number, poses[o + 5] as number, poses[o + 6] as number);
    }
  }

  requestRender(): void {
    this.dirty = true;
  }

  /** Renders if anything changed since the last frame; returns whether it rendered. */
  frame(): boolean {
    if (!this.dirty) return false;
    this.dirty = false;
    this.renderer.render(this.scene, this.camera);
    return true;
  }

  get drawCalls(): number {
    return this.renderer.info.render.calls;
  }

  get instanceMeshes(): readonly InstancedMesh[] {
    return this.instances.meshes;
  }

  cameraKey(key: string): boolean {
    if (!applyCameraKey({ camera: this.camera, target: this.controls.target }, key)) return false;
    this.controls.update();
    this.requestRender();
    return true;
  }

  /** Selects the object under the pointer (a click, not a drag). */
  private pick(clientX: number, clientY: number): void {
    const r = this.renderer.domElement.getBoundingClientRect();
    this.pointer.set(((clientX - r.left) / r.width) * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1);
    this.raycaster.setFromCamera(this.pointer, this.camera);
    let best = -1;
    let bestDistance = Infinity;
    for (const mesh of this.instances.meshes) {
      if (mesh.count === 0) continue;
      // The instances move while playing, so their bounds are recomputed for each pick.
      mesh.boundingSphere = null;
      mesh.boundingBox = null;
      for (const hit of this.raycaster.intersectObject(mesh, false)) {
        if (hit.instanceId !== undefined && hit.distance < bestDistance) {
          bestDistance = hit.distance;
          best = this.instances.objectIndex(mesh, hit.instanceId);
        }
      }
    }
    if (best >= 0) this.onPick?.(best);
  }

  resize(): void {
    const w = Math.max(1, this.element.clientWidth);
    const h = Math.max(1, this.element.clientHeight);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.requestRender();
    this.frame();
  }

  private refreshSelection(objects: readonly SceneObject[]): void {
    this.objects = objects;
    const i = this.selected;
    const ok = i >= 0 && i < objects.length;
    this.selection.visible = ok;
    if (ok) this.selection.geometry = this.selectionGeometries[this.instances.typeIndexOf(i)] as BufferGeometry;
    this.placeSelection();
    this.overlays.selectPath(ok ? i : -1);
    if (this.motion) this.overlays.rebuildKeys(this.motion, this.show, ok ? i : -1, this.currentKey);
    this.placeGizmo();
    this.requestRender();
  }

  private placeGizmo(): void {
    const key = this.objects[this.selected]?.keyframes[this.currentKey];
    if (key && this.gizmoEnabled) {
      if (!this.gizmo.dragging) {
        this.gizmoTarget.position.set(key.position[0], key.position[1], key.position[2]);
        this.gizmoTarget.rotation.set(key.rotation[0] / RAD, key.rotation[1] / RAD, key.rotation[2] / RAD, 'XYZ');
      }
      if (!this.gizmo.object) this.gizmo.attach(this.gizmoTarget);
    } else if (this.gizmo.object) {
      this.gizmo.detach();
    }
    this.requestRender();
  }
}
