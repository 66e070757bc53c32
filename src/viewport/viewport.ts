// The 3D animation window: the only module besides its helpers that talks to three.js. It draws
// the document the editor gives it and reads the selection and the view settings from the
// session (view-session.ts), keeping no copy of them; it implements the editor's View (app/view.ts).
import {
  AmbientLight, BackSide, BoxGeometry, Color, DirectionalLight, HemisphereLight, Mesh, MeshBasicMaterial, Object3D,
  OrthographicCamera, PerspectiveCamera, Scene, Vector3, WebGLRenderer, type BufferGeometry, type InstancedMesh, type Raycaster,
} from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import type { Asset, SceneObject, Vec3Tuple } from '../core/model/types.ts';
import { listSplice, type ListSplice } from '../core/model/list-splice.ts';
import { KEY_STRIDE, type PreparedMotion } from '../core/motion/prepared-motion.ts';
import { LOOK_STRIDE } from '../core/motion/look.ts';
import { POSE_STRIDE, type SceneMotion } from '../core/motion/scene-motion.ts';
import { applyCameraKey, HOME_POSITION, HOME_TARGET } from './camera-keys.ts';
import { CameraFrustums, frustumPickGeometry } from './camera-frustum.ts';
import { BACKGROUND_COLOR, SELECTION_COLOR } from './colors.ts';
import { CameraFly, framing, pathPoints } from './frame-camera.ts';
import { FrameTicks } from './frame-ticks.ts';
import { FrameAxes } from './frame-axes.ts';
import { Gizmo } from './gizmo.ts';
import { RollRing } from './roll-ring.ts';
import { GroundLock, ORBIT_DEG_PER_PX } from './ground-lock.ts';
import { createGridAndAxes } from './grid-axes.ts';
import { CAMERA_TYPE_INDEX, InstanceLayer, MODEL_TYPE, primitiveGeometry, TYPES } from './instances.ts';
import { ModelLayer } from './model-instances.ts';
import { KeyHandles } from './key-handles.ts';
import { LookThrough } from './look-through.ts';
import { EXPORT_LAYER } from './layers.ts';
import { applyNumpadView, type NumpadView } from './numpad-views.ts';
import { OffscreenRenderer, type CameraView, type OffscreenOptions } from './offscreen.ts';
import { syncOrthographic } from './projection.ts';
import { OverlayLayer, type SampledPaths } from './overlays.ts';
import { PathLegend } from './path-colors.ts';
import { Picker } from './picker.ts';
import { SelectionOutlines } from './selection-outlines.ts';
import { ViewGestures, type Hover, type ViewEvents } from './view-gestures.ts';
import { NO_SESSION, type SessionChanges, type ViewSession } from './view-session.ts';

export type { ToolMode } from './view-session.ts';
export type { ViewEvents } from './view-gestures.ts';

const RAD = 180 / Math.PI;
/** The user-timing name of a rebuild of every key marker. */
export const REBUILD_KEYS = 'viewport rebuild keys';

export class Viewport {
  readonly renderer: WebGLRenderer;
  readonly camera = new PerspectiveCamera(45, 1, 0.1, 2000);
  /** Used instead of `camera` to draw and pick while the view is orthographic (projection.ts). */
  private readonly ortho = new OrthographicCamera();
  private orthographic = false;
  readonly scene = new Scene();
  readonly controls: OrbitControls;
  private readonly instances: InstanceLayer;
  private readonly overlays = new OverlayLayer();
  private readonly selection: Mesh;
  /** The outlines of the other selected objects (multi-selection). */
  private readonly others: SelectionOutlines;
  private readonly selectionGeometries: BufferGeometry[];
  private readonly gizmo: Gizmo;
  private readonly gizmoTarget = new Object3D();
  private motion: SceneMotion | undefined;
  private objects: readonly SceneObject[] = [];
  private poses: Float32Array = new Float32Array(0);
  /** Scale and colour per object (LOOK_STRIDE each) while any key sets them, else undefined. */
  private looks: Float32Array | undefined;
  private dirty = true;
  /** Set by the first frame(): until then nobody draws this view (the benchmark page never does). */
  private drawing = false;
  private events: ViewEvents | undefined;
  private readonly picker: Picker;
  private readonly handles = new KeyHandles();
  private readonly gestures: ViewGestures;
  private hover: Hover = { kind: 'none' };
  private posesVersion = 0;
  /** After a full instance layout every slot needs its pose: the next setPoses writes them all. */
  private allPosesDue = true;
  private readonly fly: CameraFly;
  private readonly ticks = new FrameTicks();
  /** Version 2: forward/up ticks in the final orientation beside the frame ticks. */
  private readonly frameAxes = new FrameAxes();
  /** Version 2: the rotate gizmo edits Roll on follow path / look-at objects. */
  private readonly rollRing = new RollRing();
  /** The scene's frames per second, where the frame ticks go while the session shows them. */
  private fps = 0;
  private readonly refresh = () => this.refreshSelection();
  private readonly ground: GroundLock;
  /** What the path colours mean (View ▸ Colour paths by). */
  private readonly legend: PathLegend;
  private readonly frustums = new CameraFrustums();
  private readonly through: LookThrough;
  /** The id of the camera looked through, so that it is found again after an edit moves it in the list. */
  private throughId: string | undefined;

  /** `session`: what is selected and how the view is set; the export page has none. */
  constructor(readonly element: HTMLElement, private readonly session: ViewSession = NO_SESSION) {
    this.renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.setClearColor(BACKGROUND_COLOR);
    this.renderer.domElement.className = 'viewport-canvas';
    element.appendChild(this.renderer.domElement);

    this.scene.background = new Color(BACKGROUND_COLOR);
    const sun = new DirectionalLight(0xffffff, 1.8);
    sun.position.set(30, 60, 40);
    for (const light of [new HemisphereLight(0xdfe8ff, 0x30343c, 1.6), new AmbientLight(0xffffff, 0.25), sun]) {
      light.layers.enable(EXPORT_LAYER); // exports light the objects as the view does
      this.scene.add(light);
    }
    this.scene.add(createGridAndAxes());

    this.instances = new InstanceLayer((old, next) => {
      this.scene.remove(old);
      this.scene.add(next);
    }, new ModelLayer(() => this.modelLoaded(), this.renderer));
    for (const mesh of this.instances.meshes) this.scene.add(mesh);
    this.scene.add(this.instances.models.group);
    const o = this.overlays;
    this.scene.add(o.paths, o.selectedPath, o.markers, o.currentKey, o.tangents);

    this.scene.add(this.frustums.lines);
    this.through = new LookThrough(element);
    // A camera's outline is its frustum's pyramid (at CAMERA_TYPE_INDEX, after the primitives).
    this.selectionGeometries = [...TYPES.map((t) => primitiveGeometry(t)), frustumPickGeometry()];
    this.selection = new Mesh(this.selectionGeometries[0], new MeshBasicMaterial({ color: SELECTION_COLOR, side: BackSide }));
    this.selection.scale.setScalar(1.18);
    this.selection.visible = false;
    this.selection.name = 'selection';
    this.scene.add(this.selection);
    this.others = new SelectionOutlines(SELECTION_COLOR, (old, next) => {
      if (old) this.scene.remove(old);
      if (next) this.scene.add(next);
    });
    for (const o of this.handles.all) this.scene.add(o);
    this.picker = new Picker(this.instances, this.overlays);

    this.camera.position.set(HOME_POSITION[0], HOME_POSITION[1], HOME_POSITION[2]);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(HOME_TARGET[0], HOME_TARGET[1], HOME_TARGET[2]);
    this.controls.update();
    this.controls.addEventListener('change', () => this.requestRender());
    this.fly = new CameraFly(this.camera, this.controls.target);
    // The user takes the camera: a flight in progress ends where it is, and looking through a
    // scene camera ends (the free camera is where it was).
    this.controls.addEventListener('start', () => { this.fly.stop(); this.lookThrough(-1); });
    // A click while looking through: the picture is not the free camera's, so what the pointer
    // picks would not be what it points at; the click goes to the free view.
    element.addEventListener('pointerdown', () => this.lookThrough(-1), { capture: true });
    this.ground = new GroundLock(this.camera, this.controls);
    this.scene.add(this.ticks.points);
    this.scene.add(this.frameAxes.lines);

    this.gizmo = new Gizmo(() => this.viewCamera, this.renderer.domElement);
    this.gizmo.setSize(0.8);
    this.scene.add(this.gizmoTarget);
    this.scene.add(this.gizmo.getHelper());
    this.gizmo.addEventListener('change', () => this.requestRender());
    this.gizmo.addEventListener('dragging-changed', (e) => {
      this.controls.enabled = !e.value;
      if (e.value) this.events?.dragStart(this.rollRing.active ? 'roll' : this.gizmo.mode === 'rotate' ? 'rotate' : 'move');
      else {
        this.events?.dragEnd();
        this.placeGizmo(); // back on the key, also after Escape cancelled the drag
      }
    });
    this.gizmo.addEventListener('objectChange', () => {
      if (!this.gizmo.dragging) return; // the reset after a cancel is not a move
      const p = this.gizmoTarget.position;
      const r = this.gizmoTarget.rotation;
      if (this.rollRing.active) return this.events?.dragMove({ roll: this.rollRing.rollOf(this.gizmoTarget) });
      this.events?.dragMove(this.gizmo.mode === 'rotate' ? { rotation: [r.x * RAD, r.y * RAD, r.z * RAD] } : { position: [p.x, p.y, p.z] });
    });

    element.tabIndex = 0;
    const viewCamera = () => this.viewCamera;
    this.gestures = new ViewGestures({
      get camera() { return viewCamera(); },
      canvas: this.renderer.domElement,
      gizmo: this.gizmo,
      picker: this.picker,
      editable: () => this.editable(),
      objectUnder: (raycaster) => this.objectUnder(raycaster),
      objectsInBox: (x0, y0, x1, y1) => this.objectsInBox(x0, y0, x1, y1),
      setHover: (hover) => this.setHover(hover),
    }, element, {
      pickObject: (i) => this.events?.pickObject(i),
      pickKey: (o, k) => this.events?.pickKey(o, k),
      dragStart: (kind) => { this.controls.enabled = false; this.events?.dragStart(kind); },
      dragMove: (patch) => this.events?.dragMove(patch),
      dragEnd: () => { this.controls.enabled = true; this.events?.dragEnd(); },
      insertOnPath: (segment, u) => this.events?.insertOnPath(segment, u),
      boxSelect: (indices) => this.events?.boxSelect(indices),
      toggleObject: (i) => this.events?.toggleObject(i),
    });
    this.legend = new PathLegend(element);
    session.subscribe((c) => this.onSession(c));
    this.applyToolMode();
    this.instances.setWireframe(session.wireframe);
    this.ground.setAllowBelow(session.cameraBelowGround);
    new ResizeObserver(() => this.resize()).observe(element);
    this.resize();
  }

  /** What a change of the session means for the picture. */
  private onSession(c: SessionChanges): void {
    if (c.toolMode) { this.applyToolMode(); this.placeGizmo(); }
    if (c.wireframe) this.instances.setWireframe(this.session.wireframe);
    if (c.cameraBelowGround) this.ground.setAllowBelow(this.session.cameraBelowGround);
    if (c.pathColoring) this.applyPathColoring();
    if (c.exportSize && this.frustums.count > 0) this.frustums.write(this.poses, this.fovNow, this.exportAspect);
    // The gizmo hides while playing and comes back when the player stops.
    if (c.player) this.placeGizmo();
    if (c.selection || c.showKeyframes || c.frameTicks) this.session.whenSettled(this.refresh);
    this.requestRender();
  }

  /** Where the view reports picks, drags and path insertions. */
  onEvents(events: ViewEvents): void {
    this.events = events;
  }

  /** Escape: stops whatever drag is going on (the editor restores the document). */
  cancelDrag(): void {
    this.gestures.cancel();
    this.controls.enabled = true;
    this.placeGizmo();
  }

  get dragging(): boolean {
    return this.gestures.dragging;
  }

  /** The paths in one colour, or by the engine's speed or acceleration, with the legend. */
  private applyPathColoring(): void {
    const by = this.session.pathColoring;
    this.overlays.setColoring(this.motion, by);
    this.legend.show(by, this.overlays.colorRange);
  }

  private applyToolMode(): void {
    const mode = this.session.toolMode;
    this.gizmo.setMode(mode);
    // Rotation rings follow the key's own axes (as the local axes show); arrows stay on the world's.
    this.gizmo.setSpace(mode === 'rotate' ? 'local' : 'world');
  }

  /** The gizmo and the key handles show while the player is not running. */
  private get gizmoEnabled(): boolean {
    return !this.session.playing;
  }

  /**
   * After the document changed: re-lays out instances and re-samples the overlays. `changed`
   * lists the objects whose records changed when nothing was added, removed or retyped.
   */
  setScene(objects: readonly SceneObject[], motion: SceneMotion, structural: boolean, changed: readonly number[] = [], known?: ListSplice): void {
    const before = this.objects;
    this.motion = motion;
    this.objects = objects;
    // A splice the editor worked out is used only if it is one of these very lists' (counts agree).
    const fits = known !== undefined && known.head + known.removed + known.tail === before.length
      && known.head + known.inserted + known.tail === objects.length;
    const splice = structural ? (fits ? known : listSplice(before, objects)) : undefined;
    // Type indices of an opened file's objects, worked out as its chunks arrived (offerPaths).
    const kinds = this.offeredKinds?.objects === objects ? this.offeredKinds.kinds : undefined;
    this.offeredKinds = undefined;
    if (splice && !this.instances.splice(objects, splice)) {
      this.instances.layout(objects, kinds);
      this.allPosesDue = true; // new slots: the next poses go to every instance
    }
    if (splice) this.picker.splice(splice);
    // An opened file's cameras come from its type indices (no read of 100,000 records); an edit's from its run.
    if (kinds) this.frustums.layout(objects, (i) => kinds[i] === CAMERA_TYPE_INDEX);
    else if (splice) this.frustums.splice(objects, splice);
    else if (structural) this.frustums.layout(objects);
    this.instances.models.setObjects(objects, splice ?? (fits ? known : undefined), changed);
    if (this.throughId !== undefined) {
      const at = objects.findIndex((o) => o.id === this.throughId && o.type === 'camera');
      if (at < 0) this.lookThrough(-1);
      else this.through.start(at, objects[at]!.name);
    }
    const kept = splice ? this.overlays.splicePaths(motion, splice) : this.overlays.updatePaths(motion, changed);
    if (!kept) this.overlays.rebuildPaths(motion);
    if (this.session.pathColoring !== 'none') this.legend.show(this.session.pathColoring, this.overlays.colorRange);
    // Once, after the editor has also settled the selection on the new document.
    this.session.whenSettled(this.refresh);
  }

  /** The scene's models (its assets): each is parsed once, then drawn for the objects that name it. */
  setAssets(assets: readonly Asset[]): void {
    this.instances.models.setAssets(assets);
  }

  /** Whether every model of the scene is parsed and drawn (or refused). */
  get modelsSettled(): boolean {
    return this.instances.models.settled;
  }

  /** A model finished parsing: its instances, outline and picking bounds exist now. */
  private modelLoaded(): void {
    this.outlineBoxes.clear();
    this.refreshSelection();
    this.dirty = true;
  }

  /** The outline's shape for object `i`: its primitive, or the box of its model (cached per size). */
  private outlineGeometry(i: number): BufferGeometry {
    const t = this.instances.typeIndexOf(i);
    if (t !== MODEL_TYPE) return this.selectionGeometries[t] as BufferGeometry;
    const b = this.instances.models.boundsOf(i);
    if (!b) return this.selectionGeometries[0] as BufferGeometry;
    const key = `${b.box.min.toArray().join()} ${b.box.max.toArray().join()}`;
    let g = this.outlineBoxes.get(key);
    if (!g) {
      const size = b.box.getSize(new Vector3()), c = b.box.getCenter(new Vector3());
      g = new BoxGeometry(size.x || 0.01, size.y || 0.01, size.z || 0.01).translate(c.x, c.y, c.z);
      this.outlineBoxes.set(key, g);
    }
    return g;
  }

  private readonly outlineBoxes = new Map<string, BufferGeometry>();

  /** The scene's background colour (`#rrggbb`, version 2's `background`). */
  setBackground(hex: string): void {
    const bg = this.scene.background;
    if (bg instanceof Color && bg.getHexString() === hex.slice(1).toLowerCase()) return;
    this.scene.background = new Color(hex);
    this.renderer.setClearColor(hex);
    this.requestRender();
  }

  /**
   * Paths sampled off the page for the scene about to be set (an opened file); see
   * OverlayLayer.offerPaths. `kinds`: meshOf of each of `objects`, taken by the next setScene of
   * exactly these objects, so the swap reads no object record to lay out the instances.
   */
  offerPaths(paths: SampledPaths, kinds?: { readonly objects: readonly SceneObject[]; readonly kinds: Uint8Array }): void {
    this.overlays.offerPaths(paths);
    this.offeredKinds = kinds;
  }

  private offeredKinds: { readonly objects: readonly SceneObject[]; readonly kinds: Uint8Array } | undefined;

  /**
   * Every frame while playing (or after an edit): poses (and scale and colour) into instances; no
   * allocation. `only`: just these objects' poses changed (an edit at a standing playhead).
   */
  setPoses(poses: Float32Array, looks?: Float32Array, only?: readonly number[]): void {
    this.poses = poses;
    this.looks = looks;
    this.posesVersion++;
    this.instances.writePoses(poses, looks, this.allPosesDue ? undefined : only);
    this.allPosesDue = false;
    if (this.frustums.count > 0) this.frustums.write(poses, this.fovNow, this.exportAspect);
    this.placeSelection();
    this.dirty = true;
  }

  /** The outline follows the selected object's pose. */
  private placeSelection(): void {
    const poses = this.poses;
    const i = this.session.selectedIndex;
    if (this.selection.visible && i >= 0 && (i + 1) * POSE_STRIDE <= poses.length) {
      const o = i * POSE_STRIDE;
      this.selection.position.fromArray(poses, o);
      this.selection.quaternion.fromArray(poses, o + 3);
      this.selection.scale.setScalar(1.18 * this.scaleOf(i));
    }
    this.others.place(poses, this.scaleOfObject);
    const h = this.hover;
    const outline = this.handles.hoverOutline;
    outline.visible = h.kind === 'object' && h.index !== i && (h.index + 1) * POSE_STRIDE <= poses.length;
    if (h.kind === 'object' && outline.visible) {
      const o = h.index * POSE_STRIDE;
      outline.geometry = this.outlineGeometry(h.index);
      outline.position.fromArray(poses, o);
      outline.quaternion.fromArray(poses, o + 3);
      outline.scale.setScalar(this.hoverBaseScale * this.scaleOf(h.index));
    }
  }

  /** The hover outline's own enlargement (key-handles.ts), times the object's scale. */
  private readonly hoverBaseScale: number = this.handles.hoverOutline.scale.x;

  private readonly scaleOfObject = (i: number): number => this.scaleOf(i);

  private scaleOf(i: number): number {
    const s = this.looks?.[i * LOOK_STRIDE];
    return s === undefined ? 1 : s;
  }

  requestRender(): void {
    this.dirty = true;
  }

  /** A camera's picture is the video export's: its width / height. */
  private get exportAspect(): number {
    const { width, height } = this.session.exportSize;
    return width / height;
  }

  /** Camera object i's field of view at the playhead (degrees; NaN for an object that is not one). */
  private readonly fovNow = (i: number): number => this.motion?.fovAt(i, this.session.timeSec) ?? NaN;

  /** View ▸ Look through camera: camera object `index`'s picture; −1 back to the free view. */
  lookThrough(index: number): void {
    const o = this.objects[index];
    if (index >= 0 && o?.type === 'camera') {
      this.fly.stop();
      this.throughId = o.id;
      this.through.start(index, o.name);
    } else {
      if (this.through.index < 0) return;
      this.throughId = undefined;
      this.through.stop();
    }
    this.requestRender();
  }

  get lookingThrough(): number {
    return this.through.index;
  }

  /** Renders if anything changed since the last frame; returns whether it rendered. */
  frame(): boolean {
    this.gestures.frame();
    if (this.fly.step(performance.now())) this.controls.update();
    this.drawing = true;
    if (!this.dirty) return false;
    this.dirty = false;
    if (this.through.index >= 0) {
      this.through.place(this.poses, this.fovNow(this.through.index), this.exportAspect);
      this.through.render(this.renderer, this.scene);
    } else {
      this.renderer.render(this.scene, this.viewCamera);
    }
    return true;
  }

  /** The camera the view draws with: the perspective one, or the orthographic one matched to it. */
  get viewCamera(): PerspectiveCamera | OrthographicCamera {
    if (!this.orthographic) return this.camera;
    syncOrthographic(this.ortho, this.camera, this.controls.target);
    return this.ortho;
  }

  get projection(): 'perspective' | 'orthographic' {
    return this.orthographic ? 'orthographic' : 'perspective';
  }

  /** Numpad 5: perspective ↔ orthographic. The gizmo picks and sizes its handles with the same camera. */
  toggleProjection(): void {
    this.lookThrough(-1);
    this.orthographic = !this.orthographic;
    this.gizmo.camera = this.viewCamera;
    this.requestRender();
  }

  /** The live camera as an export takes it (the perspective one, also while the view is orthographic). */
  get cameraView(): CameraView {
    const c = this.camera;
    return { position: [c.position.x, c.position.y, c.position.z], quaternion: [c.quaternion.x, c.quaternion.y, c.quaternion.z, c.quaternion.w], fov: c.fov, near: c.near, far: c.far };
  }

  /** The length of the motion the view shows (its last key's time), 0 before setScene. */
  get motionDurationSec(): number {
    return this.motion?.durationSec ?? 0;
  }

  /**
   * A renderer of this view's scene off the screen, at the times of the motion the editor gave the
   * view (setScene): exports draw with it and the view stays as it is (offscreen.ts).
   */
  offscreen(options: OffscreenOptions): OffscreenRenderer {
    if (!this.motion) throw new Error('the view has no scene to render yet (setScene comes first)');
    return new OffscreenRenderer(this.scene, this.instances, this.motion, options);
  }

  get drawCalls(): number {
    return this.renderer.info.render.calls;
  }

  get instanceMeshes(): readonly InstancedMesh[] {
    return this.instances.meshes;
  }

  /** The object an instance of one of instanceMeshes stands for. */
  objectIndexOf(mesh: InstancedMesh, instance: number): number {
    return this.instances.objectIndex(mesh, instance);
  }

  cameraKey(key: string): boolean {
    this.fly.stop();
    this.lookThrough(-1);
    if (!applyCameraKey({ camera: this.camera, target: this.controls.target }, key)) return false;
    this.controls.update();
    this.requestRender();
    return true;
  }

  numpadView(view: NumpadView): void {
    this.lookThrough(-1);
    if (view === 'bottom') this.ground.allowChosenView();
    else this.ground.endChosenView();
    applyNumpadView({ camera: this.camera, target: this.controls.target }, view);
    this.controls.update();
    this.requestRender();
  }

  /**
   * Flies the camera (about 0.3 s) so the paths of these objects, or of all objects, fill the
   * view, keeping its direction. Returns false when there is nothing to frame.
   */
  frameObjects(indices: readonly number[] | 'all'): boolean {
    const motion = this.motion;
    if (!motion) return false;
    const all = indices === 'all';
    const n = all ? motion.count : indices.length;
    const list = Array.from({ length: n }, (_, j) => motion.motion(all ? j : indices[j]!));
    const to = framing(this.camera, this.controls.target, pathPoints(list));
    if (!to) return false;
    this.lookThrough(-1);
    this.fly.start(to, performance.now());
    this.requestRender();
    return true;
  }

  /** The camera is flying to a framing (for tests and the bench). */
  get flying(): boolean {
    return this.fly.flying;
  }

  /** The scene's frames per second: the frame ticks (View ▸ Show frame ticks) are at each frame. */
  setFrameRate(fps: number): void {
    if (fps === this.fps) return;
    this.fps = fps;
    if (this.session.frameTicks) this.session.whenSettled(this.refresh);
  }

  get frameTickCount(): number {
    return this.ticks.count;
  }

  /** Version 2: the forward/up tick pairs drawn beside the frame ticks (frame-axes.ts). */
  get frameAxisCount(): number {
    return this.frameAxes.ticks;
  }

  /** The point the camera orbits (a new object appears below it). */
  get orbitTarget(): Vec3Tuple {
    const t = this.controls.target;
    return [t.x, t.y, t.z];
  }

  focus(): void {
    this.element.focus();
  }

  /** The nearest object the ray hits (−1: none), through the picker's spatial index. */
  private objectUnder(raycaster: Raycaster): number {
    return this.picker.objectAt(raycaster, this.poses, Math.min(this.objects.length, Math.floor(this.poses.length / POSE_STRIDE)), this.posesVersion);
  }

  /** The objects whose posed centre projects inside the box (CSS px of the view), in document order. */
  private objectsInBox(x0: number, y0: number, x1: number, y1: number): number[] {
    const cam = this.viewCamera;
    cam.updateMatrixWorld();
    const w = Math.max(1, this.element.clientWidth), h = Math.max(1, this.element.clientHeight);
    const n = Math.min(this.objects.length, Math.floor(this.poses.length / POSE_STRIDE));
    const v = new Vector3();
    const out: number[] = [];
    for (let i = 0; i < n; i++) {
      const o = i * POSE_STRIDE;
      v.fromArray(this.poses, o).project(cam);
      if (v.z < -1 || v.z > 1) continue; // behind the camera or past its far plane
      const x = ((v.x + 1) / 2) * w, y = ((1 - v.y) / 2) * h;
      if (x >= x0 && x <= x1 && y >= y0 && y <= y1) out.push(i);
    }
    return out;
  }

  /** The current key while it can be edited in the view (an object selected, not playing). */
  private editable(): { motion: PreparedMotion; index: number; key: number; tangent: number; handles: boolean } | undefined {
    const i = this.session.selectedIndex;
    const k = this.session.currentKey;
    const key = this.objects[i]?.keyframes[k];
    if (!key || !this.gizmoEnabled || !this.motion || i >= this.motion.count) return undefined;
    // With Show keyframes on None the handles are not drawn, so they cannot be grabbed either.
    return { motion: this.motion.motion(i), index: i, key: k, tangent: key.tangent, handles: this.session.showKeyframes !== 'none' };
  }

  private setHover(hover: Hover): void {
    if (hoverKey(hover) === hoverKey(this.hover)) return;
    this.hover = hover;
    const canvas = this.renderer.domElement;
    canvas.style.cursor = hover.kind === 'object' ? 'pointer' : hover.kind === 'marker' ? 'move' : hover.kind === 'tangent' ? 'ew-resize' : '';
    const m = hover.kind === 'marker' && this.motion && hover.object < this.motion.count ? this.motion.motion(hover.object) : undefined;
    const k = hover.kind === 'marker' ? hover.key * KEY_STRIDE : 0;
    this.handles.showHoverPoint(m ? { x: m.keyPose[k]!, y: m.keyPose[k + 1]!, z: m.keyPose[k + 2]! } : undefined);
    this.placeSelection();
    this.requestRender();
  }

  /** What a pointer at canvas pixel (x, y) would hover (the bench measures this). */
  probe(x: number, y: number): Hover {
    return this.gestures.hoverTarget(x, y);
  }

  resize(): void {
    const w = Math.max(1, this.element.clientWidth);
    const h = Math.max(1, this.element.clientHeight);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    // OrbitControls turns by 2π · rotateSpeed per canvas height; this keeps degrees per pixel fixed.
    this.controls.rotateSpeed = (ORBIT_DEG_PER_PX * h) / 360;
    this.camera.updateProjectionMatrix();
    this.requestRender();
    // Drawn at once, as the resize cleared the canvas (else one blank frame shows). Not before the
    // app's frame loop has drawn: a page that never draws (?bench) must not draw here either, as
    // one SwiftShader frame of a big scene holds the page for seconds.
    if (this.drawing) this.frame();
  }

  /** The selection outline, the selected path, the frame ticks, the key markers and the gizmo, from the session. */
  private refreshSelection(): void {
    const objects = this.objects;
    const i = this.session.selectedIndex;
    const ok = i >= 0 && i < objects.length;
    this.selection.visible = ok;
    if (ok) this.selection.geometry = this.outlineGeometry(i);
    this.others.set(this.otherSelected(), (x) => this.outlineGeometry(x));
    this.placeSelection();
    this.overlays.selectPath(ok ? i : -1);
    const fps = this.session.frameTicks ? this.fps : 0;
    this.ticks.update(ok && fps > 0 && this.motion && i < this.motion.count ? this.motion.motion(i) : undefined, fps);
    this.frameAxes.update(ok && fps > 0 ? this.motion : undefined, i, fps);
    if (this.motion) this.rebuildKeys(this.motion, ok ? i : -1);
    if (this.hover.kind !== 'none') this.setHover({ kind: 'none' }); // what was under the pointer may have moved
    this.placeGizmo();
    this.requestRender();
  }

  /** The indices of the selected objects after the first (none without a multi-selection). */
  private otherSelected(): number[] {
    const ids = this.session.selection.objects;
    if (ids.length < 2) return [];
    const wanted = new Set(ids.slice(1));
    const out: number[] = [];
    const objects = this.objects;
    for (let i = 0; i < objects.length && out.length < wanted.size; i++) if (wanted.has(objects[i]!.id)) out.push(i);
    return out;
  }

  /**
   * Every key marker again: the costly part of a selection change, so it is one user-timing entry
   * (`viewport rebuild keys`, read by `npm run bench:viewport` to count them per edit).
   */
  private rebuildKeys(motion: SceneMotion, selected: number): void {
    const t0 = performance.now();
    this.overlays.rebuildKeys(motion, this.session.showKeyframes, selected, this.session.currentKey);
    performance.clearMeasures(REBUILD_KEYS);
    performance.measure(REBUILD_KEYS, { start: t0, end: performance.now() });
  }

  private placeGizmo(): void {
    const key = this.objects[this.session.selectedIndex]?.keyframes[this.session.currentKey];
    const edit = this.editable();
    this.handles.showTangentEnds(edit?.handles ? this.picker.tangentEnds(edit.motion, edit.key) : undefined);
    this.handles.showLocalAxes(key && this.gizmoEnabled && this.session.showKeyframes !== 'none'
      ? { x: key.position[0], y: key.position[1], z: key.position[2], rx: key.rotation[0] / RAD, ry: key.rotation[1] / RAD, rz: key.rotation[2] / RAD }
      : undefined);
    if (key && this.gizmoEnabled) {
      if (!this.gizmo.dragging) {
        this.gizmoTarget.position.set(key.position[0], key.position[1], key.position[2]);
        this.gizmoTarget.rotation.set(key.rotation[0] / RAD, key.rotation[1] / RAD, key.rotation[2] / RAD, 'XYZ');
        this.rollRing.place(this.gizmo, this.gizmoTarget, this.motion, this.session.selectedIndex, this.session.currentKey, key);
      }
      if (!this.gizmo.object) this.gizmo.attach(this.gizmoTarget);
    } else if (this.gizmo.object) {
      this.gizmo.detach();
    }
    this.requestRender();
  }
}

/** Equal for the same thing under the pointer. */
function hoverKey(h: Hover): string {
  return h.kind === 'object' ? `o${h.index}` : h.kind === 'marker' ? `m${h.object}:${h.key}` : h.kind;
}
