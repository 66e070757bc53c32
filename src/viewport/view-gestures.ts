// The pointer in the 3D view: what a press, a drag, a click, a double-click and a hover mean.
// In order of precedence under the pointer:
//   1. an end of the current key's tangent handle: drag along the handle to change its length;
//   2. the gizmo (TransformControls: axes, planes, centre; it handles its own drag);
//   3. a keyframe marker: press selects the key, dragging moves it in the plane facing the camera;
//   4. an object: a click selects it;
//   5. otherwise the camera orbits (OrbitControls); with Shift, a drag draws a box that adds the
//      objects inside it to the selection, and a Shift-click adds or removes one object.
// Double-clicking the selected object's path inserts a key there. Shift snaps: positions to the
// grid, rotations to 15°, tangent lengths to tenths. Our listeners run in the capture phase on the
// view's element, so a press we take never reaches OrbitControls or the gizmo.
import { Plane, Raycaster, Vector2, Vector3, type OrthographicCamera, type PerspectiveCamera } from 'three';
import { ORTHO_BACK } from './projection.ts';
import type { TransformControls } from 'three/addons/controls/TransformControls.js';
import { round3 } from '../core/math/round.ts';
import { LIMITS } from '../core/model/schema.ts';
import type { Vec3Tuple } from '../core/model/types.ts';
import type { PreparedMotion } from '../core/motion/prepared-motion.ts';
import { KEY_STRIDE } from '../core/motion/prepared-motion.ts';
import { GRID_STEP } from './grid-axes.ts';
import { PICK_PIXELS, type Picker } from './picker.ts';

/** `roll`: the rotate gizmo on a follow path / look-at object (roll-ring.ts). */
export type DragKind = 'move' | 'rotate' | 'tangent' | 'roll';

/** What the view tells the editor. */
export interface ViewEvents {
  pickObject(index: number): void;
  pickKey(object: number, key: number): void;
  /** A drag starts: from here until dragEnd every dragMove replaces the last (one undo step). */
  dragStart(kind: DragKind): void;
  dragMove(patch: { position?: Vec3Tuple; rotation?: Vec3Tuple; tangent?: number; roll?: number }): void;
  dragEnd(): void;
  insertOnPath(segment: number, u: number): void;
  /** Shift-drag on empty space: the objects whose centre lies in the box join the selection. */
  boxSelect(indices: readonly number[]): void;
  /** Shift-click on an object: it joins the selection or leaves it. */
  toggleObject(index: number): void;
}

/** What the gestures need from the view. */
export interface GestureHost {
  readonly camera: PerspectiveCamera | OrthographicCamera;
  readonly canvas: HTMLCanvasElement;
  readonly gizmo: TransformControls;
  readonly picker: Picker;
  /** The selected object's motion and current key while editing is possible (not playing). */
  editable(): { motion: PreparedMotion; index: number; key: number; tangent: number; handles: boolean } | undefined;
  objectUnder(raycaster: Raycaster): number;
  /** The objects whose centre is drawn inside the box (the view's CSS px). */
  objectsInBox(x0: number, y0: number, x1: number, y1: number): number[];
  setHover(hover: Hover): void;
}

export type Hover =
  | { kind: 'none' }
  | { kind: 'object'; index: number }
  | { kind: 'marker'; object: number; key: number }
  | { kind: 'tangent' };

const ROTATION_SNAP = Math.PI / 12;
const TANGENT_SNAP = 0.1;
const DRAG_THRESHOLD = 3; // pixels before a press on a marker becomes a drag
const TANGENT_MAX = LIMITS.maxTangent;

type State =
  | { kind: 'idle' }
  | { kind: 'click'; x: number; y: number } // a press that may become a click (or an orbit)
  | { kind: 'marker-pressed'; x: number; y: number; pointer: number }
  | { kind: 'box'; x: number; y: number; pointer: number; moved: boolean }
  | { kind: 'marker-drag'; plane: Plane; offset: Vector3; pointer: number }
  | { kind: 'tangent-drag'; origin: Vector3; direction: Vector3; handleLength: number; startTangent: number; sign: number; pointer: number };

export class ViewGestures {
  private state: State = { kind: 'idle' };
  private readonly raycaster = new Raycaster();
  private readonly ndc = new Vector2();
  private hoverAt: { x: number; y: number } | undefined;
  private readonly hit = new Vector3();
  /** The box of a Shift-drag, drawn over the canvas. */
  private readonly box: HTMLElement;

  constructor(private readonly host: GestureHost, element: HTMLElement, private readonly events: ViewEvents) {
    this.box = element.ownerDocument.createElement('div');
    this.box.className = 'view-box';
    this.box.hidden = true;
    element.append(this.box);
    element.addEventListener('pointerdown', (e) => this.down(e), { capture: true });
    element.addEventListener('pointermove', (e) => this.move(e), { capture: true });
    element.addEventListener('pointerup', (e) => this.up(e), { capture: true });
    // A cancelled pointer (the browser took it over) ends a drag as letting go would.
    element.addEventListener('pointercancel', (e) => this.up(e), { capture: true });
    element.addEventListener('pointerleave', () => { this.hoverAt = undefined; this.host.setHover({ kind: 'none' }); });
    element.addEventListener('dblclick', (e) => this.doubleClick(e));
  }

  get dragging(): boolean {
    return this.state.kind === 'marker-drag' || this.state.kind === 'tangent-drag' || this.host.gizmo.dragging;
  }

  /** Escape: ends any drag without a further move (the editor has already put the key back). */
  cancel(): void {
    const s = this.state;
    if ('pointer' in s && this.host.canvas.hasPointerCapture(s.pointer)) this.host.canvas.releasePointerCapture(s.pointer);
    this.state = { kind: 'idle' };
    this.box.hidden = true;
    // Ends TransformControls' drag as its pointerup would; our 'dragging-changed' handler then
    // reports dragEnd, which the editor ignores after a cancel.
    if (this.host.gizmo.dragging) this.host.gizmo.pointerUp(null);
  }

  /** Work the last pointer move asked for, done once per frame. */
  frame(): void {
    const at = this.hoverAt;
    if (!at || this.state.kind !== 'idle') return;
    this.hoverAt = undefined;
    this.host.setHover(this.hoverTarget(at.x, at.y));
  }

  private down(e: PointerEvent): void {
    if (e.button !== 0 || this.host.gizmo.dragging) return;
    const { x, y } = this.local(e);
    const edit = this.host.editable();
    if (edit?.handles) {
      const grab = this.tangentEndAt(edit.motion, edit.key, x, y);
      if (grab) {
        e.stopPropagation();
        this.host.canvas.setPointerCapture(e.pointerId);
        this.state = { ...grab, kind: 'tangent-drag', startTangent: edit.tangent, pointer: e.pointerId };
        this.events.dragStart('tangent');
        return;
      }
    }
    if (this.host.gizmo.axis !== null) {
      this.state = { kind: 'idle' };
      return;
    }
    this.aim(x, y);
    const marker = this.host.picker.markerAt(this.raycaster, this.tanPerPixel());
    if (marker) {
      e.stopPropagation();
      this.host.canvas.setPointerCapture(e.pointerId);
      this.events.pickKey(marker.object, marker.key);
      this.state = { kind: 'marker-pressed', x, y, pointer: e.pointerId };
      return;
    }
    if (e.shiftKey) {
      // Taken before OrbitControls (whose Shift-drag would pan; the right button still pans).
      e.stopPropagation();
      this.host.canvas.setPointerCapture(e.pointerId);
      this.state = { kind: 'box', x, y, pointer: e.pointerId, moved: false };
      return;
    }
    this.state = { kind: 'click', x, y };
  }

  private drawBox(s: { x: number; y: number }, x: number, y: number): void {
    const b = this.box;
    b.hidden = false;
    b.style.left = `${Math.min(s.x, x)}px`;
    b.style.top = `${Math.min(s.y, y)}px`;
    b.style.width = `${Math.abs(x - s.x)}px`;
    b.style.height = `${Math.abs(y - s.y)}px`;
  }

  private move(e: PointerEvent): void {
    // The gizmo reads its snap on each move, so Shift can be pressed or let go mid-drag.
    this.host.gizmo.setTranslationSnap(e.shiftKey ? GRID_STEP : null);
    this.host.gizmo.setRotationSnap(e.shiftKey ? ROTATION_SNAP : null);
    const { x, y } = this.local(e);
    const s = this.state;
    if (s.kind === 'box') {
      e.stopPropagation();
      if (!s.moved && Math.hypot(x - s.x, y - s.y) < DRAG_THRESHOLD) return;
      s.moved = true;
      this.drawBox(s, x, y);
      return;
    }
    if (s.kind === 'marker-pressed') {
      e.stopPropagation();
      if (Math.hypot(x - s.x, y - s.y) < DRAG_THRESHOLD) return;
      const edit = this.host.editable();
      if (!edit) return;
      const k = edit.key * KEY_STRIDE;
      const key = new Vector3(edit.motion.keyPose[k], edit.motion.keyPose[k + 1], edit.motion.keyPose[k + 2]);
      const normal = this.host.camera.getWorldDirection(new Vector3());
      const plane = new Plane().setFromNormalAndCoplanarPoint(normal, key);
      // Where the press was on that plane: the key keeps its offset from the pointer.
      this.aim(s.x, s.y);
      const start = this.raycaster.ray.intersectPlane(plane, new Vector3()) ?? key.clone();
      this.state = { kind: 'marker-drag', plane, offset: key.sub(start), pointer: s.pointer };
      this.events.dragStart('move');
    }
    const d = this.state;
    if (d.kind === 'marker-drag') {
      e.stopPropagation();
      this.aim(x, y);
      if (!this.raycaster.ray.intersectPlane(d.plane, this.hit)) return;
      const p = this.hit.add(d.offset);
      const snap = (v: number) => (e.shiftKey ? Math.round(v / GRID_STEP) * GRID_STEP : v);
      this.events.dragMove({ position: [snap(p.x), snap(p.y), snap(p.z)] });
      return;
    }
    if (d.kind === 'tangent-drag') {
      e.stopPropagation();
      this.aim(x, y);
      const along = closestAlongLine(this.raycaster.ray.origin, this.raycaster.ray.direction, d.origin, d.direction);
      let tangent = Math.max(0, (along * d.sign) / d.handleLength) * d.startTangent;
      if (e.shiftKey) tangent = Math.round(tangent / TANGENT_SNAP) * TANGENT_SNAP;
      tangent = Math.min(TANGENT_MAX, round3(tangent));
      this.events.dragMove({ tangent });
      return;
    }
    if (e.buttons === 0) this.hoverAt = { x, y };
  }

  private up(e: PointerEvent): void {
    const s = this.state;
    this.state = { kind: 'idle' };
    // pointerup comes once, for the last button let go (which need not be the left one), so a
    // drag ends here whatever the button.
    if ('pointer' in s && this.host.canvas.hasPointerCapture(s.pointer)) this.host.canvas.releasePointerCapture(s.pointer);
    if (s.kind === 'box') {
      e.stopPropagation();
      this.box.hidden = true;
      const { x, y } = this.local(e);
      if (s.moved) this.events.boxSelect(this.host.objectsInBox(Math.min(s.x, x), Math.min(s.y, y), Math.max(s.x, x), Math.max(s.y, y)));
      else {
        this.aim(x, y);
        const index = this.host.objectUnder(this.raycaster);
        if (index >= 0) this.events.toggleObject(index);
      }
    } else if (s.kind === 'marker-drag' || s.kind === 'tangent-drag') {
      e.stopPropagation();
      this.events.dragEnd();
    } else if (s.kind === 'marker-pressed') {
      e.stopPropagation();
    } else if (s.kind === 'click' && e.button === 0) {
      const { x, y } = this.local(e);
      if (Math.hypot(x - s.x, y - s.y) < 4) {
        this.aim(x, y);
        const index = this.host.objectUnder(this.raycaster);
        if (index >= 0) this.events.pickObject(index);
      }
    }
  }

  private doubleClick(e: MouseEvent): void {
    const edit = this.host.editable();
    if (!edit) return;
    const { x, y } = this.local(e);
    const r = this.host.canvas.getBoundingClientRect();
    const at = this.host.picker.pathPointAt(edit.motion, this.host.camera, r.width, r.height, x, y);
    if (at) this.events.insertOnPath(at.segment, at.u);
  }

  hoverTarget(x: number, y: number): Hover {
    const edit = this.host.editable();
    if (edit?.handles && this.tangentEndAt(edit.motion, edit.key, x, y)) return { kind: 'tangent' };
    if (this.host.gizmo.axis !== null) return { kind: 'none' };
    this.aim(x, y);
    const marker = this.host.picker.markerAt(this.raycaster, this.tanPerPixel());
    if (marker) return { kind: 'marker', ...marker };
    const index = this.host.objectUnder(this.raycaster);
    return index >= 0 ? { kind: 'object', index } : { kind: 'none' };
  }

  /** The handle end within PICK_PIXELS of the pointer, as a drag along the handle's line. */
  private tangentEndAt(m: PreparedMotion, key: number, x: number, y: number) {
    const ends = this.host.picker.tangentEnds(m, key);
    if (!ends) return undefined;
    const r = this.host.canvas.getBoundingClientRect();
    const near = (p: Vector3) => {
      const s = p.clone().project(this.host.camera);
      return s.z < 1 && Math.hypot((s.x + 1) / 2 * r.width - x, (1 - s.y) / 2 * r.height - y) <= PICK_PIXELS;
    };
    const sign = near(ends.plus) ? 1 : near(ends.minus) ? -1 : 0;
    if (sign === 0) return undefined;
    const direction = ends.plus.clone().sub(ends.p);
    const handleLength = direction.length();
    if (!(handleLength > 0)) return undefined;
    return { origin: ends.p, direction: direction.divideScalar(handleLength), handleLength, sign };
  }

  private local(e: MouseEvent): { x: number; y: number } {
    const r = this.host.canvas.getBoundingClientRect();
    return { x: e.clientX - r.left, y: e.clientY - r.top };
  }

  /** Points the raycaster through the pixel (x, y) of the canvas. */
  private aim(x: number, y: number): void {
    const r = this.host.canvas.getBoundingClientRect();
    this.ndc.set((x / r.width) * 2 - 1, -(y / r.height) * 2 + 1);
    const c = this.host.camera;
    this.raycaster.setFromCamera(this.ndc, c);
    // An orthographic ray starts in the camera's plane; what is drawn behind it can be picked too.
    if ('isOrthographicCamera' in c) this.raycaster.ray.origin.addScaledVector(this.raycaster.ray.direction, -ORTHO_BACK);
  }

  /**
   * tan of the angle one CSS pixel spans at the centre of the view. An orthographic pixel is a
   * fixed width; seen from where aim() starts the ray, ORTHO_BACK behind the camera, it is this
   * angle (to within the scene's depth over ORTHO_BACK).
   */
  private tanPerPixel(): number {
    const r = this.host.canvas.getBoundingClientRect();
    const c = this.host.camera;
    if ('isOrthographicCamera' in c) return (c.top - c.bottom) / c.zoom / Math.max(1, r.height) / ORTHO_BACK;
    return (2 * Math.tan((c.fov * Math.PI) / 360)) / Math.max(1, r.height);
  }
}

/**
 * Signed distance along the line (origin o, unit direction d) of the point on it closest to the
 * ray (origin ro, unit direction rd).
 */
function closestAlongLine(ro: Vector3, rd: Vector3, o: Vector3, d: Vector3): number {
  const w = o.clone().sub(ro);
  const b = d.dot(rd);
  const denom = 1 - b * b;
  if (denom < 1e-9) return -w.dot(d); // nearly parallel: where the ray's origin projects
  return (b * w.dot(rd) - w.dot(d)) / denom;
}
