// The ground grid on the XZ plane (−50…50, step 2, as in the thesis) and labelled axes.
import {
  BufferGeometry, CanvasTexture, Float32BufferAttribute, GridHelper, Group, LineBasicMaterial, LineSegments,
  Sprite, SpriteMaterial,
} from 'three';
import { alsoOnLayer, EXPORT_HELPERS_LAYER } from './layers.ts';

/** The grid's cell size in world units: Shift snaps dragged keys to multiples of it. */
export const GRID_STEP = 2;
const GRID_SIZE = 100;

// Axes as long as a few grid cells, so the labels stay in view; the grid shows the extent.
const AXIS_LENGTH = 14;

export function createGridAndAxes(): Group {
  const group = new Group();
  group.name = 'grid-axes';
  const grid = new GridHelper(GRID_SIZE, GRID_SIZE / GRID_STEP, 0x596273, 0x363c48);
  group.add(grid);

  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new Float32BufferAttribute(
    [0, 0, 0, AXIS_LENGTH, 0, 0, 0, 0, 0, 0, AXIS_LENGTH, 0, 0, 0, 0, 0, 0, AXIS_LENGTH], 3));
  geometry.setAttribute('color', new Float32BufferAttribute(
    [1, 0.3, 0.3, 1, 0.3, 0.3, 0.35, 0.9, 0.4, 0.35, 0.9, 0.4, 0.35, 0.55, 1, 0.35, 0.55, 1], 3));
  const axes = new LineSegments(geometry, new LineBasicMaterial({ vertexColors: true, depthTest: false }));
  axes.renderOrder = 1;
  group.add(axes);

  group.add(label('X', '#ff6b6b', AXIS_LENGTH + 1.5, 0, 0));
  group.add(label('Y', '#6be07a', 0, AXIS_LENGTH + 1.5, 0));
  group.add(label('Z', '#6b9bff', 0, 0, AXIS_LENGTH + 1.5));
  alsoOnLayer(group, EXPORT_HELPERS_LAYER);
  return group;
}

function label(text: string, color: string, x: number, y: number, z: number): Sprite {
  const canvas = document.createElement('canvas');
  canvas.width = 64;
  canvas.height = 64;
  const ctx = canvas.getContext('2d');
  if (ctx) {
    ctx.font = 'bold 48px sans-serif';
    ctx.fillStyle = color;
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText(text, 32, 34);
  }
  const sprite = new Sprite(new SpriteMaterial({ map: new CanvasTexture(canvas), depthTest: false }));
  sprite.position.set(x, y, z);
  sprite.scale.set(3, 3, 1);
  sprite.name = `axis-${text}`;
  return sprite;
}
