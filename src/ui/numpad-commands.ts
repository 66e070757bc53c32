// The numpad, matched on event.code so that NumLock does not matter (with it off, numpad . arrives
// as Delete and 7 as Home): 1/3/7 front/right/top, with Ctrl the opposite side; 5 switches
// perspective and orthographic; . frames the selection. Numpad 0 looks through a camera, and no numpad key deletes.
import type { Command } from './commands.ts';
import type { EditorApi } from './editor-api.ts';
import type { NumpadView } from '../viewport/numpad-views.ts';

const onNumpad = (code: string, withCtrl: boolean) => (e: KeyboardEvent) =>
  e.code === code && (e.ctrlKey || e.metaKey) === withCtrl && !e.altKey && !e.shiftKey;

function view(id: string, label: string, digit: string, withCtrl: boolean, v: NumpadView): Command {
  return {
    id, label, shortcut: `${withCtrl ? 'Ctrl+' : ''}Numpad ${digit}`,
    keys: onNumpad(`Numpad${digit}`, withCtrl), run: (a) => a.numpadView(v),
  };
}

/** Frame selected comes with its own command; until the editor has it, numpad . does nothing. */
const frameSelected = (a: EditorApi) => (a as Partial<{ frameSelected(): void }>).frameSelected?.();

export const NUMPAD_COMMANDS: readonly Command[] = [
  view('numpad-front', 'Front view (numpad)', '1', false, 'front'),
  view('numpad-back', 'Back view (numpad)', '1', true, 'back'),
  view('numpad-right', 'Right view (numpad)', '3', false, 'right'),
  view('numpad-left', 'Left view (numpad)', '3', true, 'left'),
  view('numpad-top', 'Top view (numpad)', '7', false, 'top'),
  view('numpad-bottom', 'Bottom view (numpad)', '7', true, 'bottom'),
  { id: 'numpad-projection', label: 'Perspective / orthographic (numpad)', shortcut: 'Numpad 5', keys: onNumpad('Numpad5', false), run: (a) => a.toggleProjection() },
  // Numpad 0, as in Blender: through the selected (or first) camera; again, back to the free view.
  { id: 'look-through', label: 'Look through camera', shortcut: 'Numpad 0', keys: onNumpad('Numpad0', false), run: (a) => a.lookThroughCamera() },
  { id: 'numpad-frame', label: 'Frame selected (numpad)', shortcut: 'Numpad .', keys: onNumpad('NumpadDecimal', false), run: frameSelected },
];
