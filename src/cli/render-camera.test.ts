// `inbetween render --camera NAME`: which camera object a name picks, and the messages when none does.
import { describe, expect, it } from 'vitest';
import { createObject } from '../core/model/factory.ts';
import { findCamera } from './render.ts';

const objects = [createObject('cube', 'cube-1', 'Main'), createObject('camera', 'camera-1', 'Main'), createObject('camera', 'camera-2', 'Side')];

describe('render --camera', () => {
  it('finds a camera by its name (not another type with that name), then by its id', () => {
    expect(findCamera(objects, 'Main')).toBe('camera-1');
    expect(findCamera(objects, 'Side')).toBe('camera-2');
    expect(findCamera(objects, 'camera-2')).toBe('camera-2');
  });

  it('lists the cameras when the name is not found, says when there are none, and refuses a shared name', () => {
    expect(findCamera(objects, 'Top')).toEqual({ problem: 'the scene has no camera named "Top"; its cameras: "Main" (id camera-1), "Side" (id camera-2)' });
    expect(findCamera([objects[0]!], 'Main')).toEqual({ problem: expect.stringMatching(/no camera named "Main" \(it has no cameras/) as unknown });
    const twins = [createObject('camera', 'a', 'Cam'), createObject('camera', 'b', 'Cam')];
    expect(findCamera(twins, 'Cam')).toEqual({ problem: '2 cameras are named "Cam": give one\'s id instead (a, b)' });
  });
});
