// Every command with its menu label and shortcut, in one table: the menu bar shows the shortcuts
// beside the entries, the shortcut dialog lists them and the key handler runs them from here.
import type { EditorApi, ShellApi } from './editor-api.ts';
import { NUMPAD_COMMANDS } from './numpad-commands.ts';

export interface Command {
  readonly id: string;
  readonly label: string;
  /** As shown beside the menu entry. */
  readonly shortcut?: string;
  /** Matches a keydown event (outside text fields). */
  readonly keys?: (e: KeyboardEvent) => boolean;
  /** Only when the 3D view has focus (the thesis' camera keys). */
  readonly viewOnly?: boolean;
  /** Where the key works, for the shortcut sheet, when that is not the usual place. */
  readonly where?: string;
  /** Editing goes to `api`; files, exports, the clipboard, help and dialogs to `shell`. */
  run(api: EditorApi, shell: ShellApi): void;
  checked?(api: EditorApi): boolean;
  enabled?(api: EditorApi): boolean;
}

const ctrl = (e: KeyboardEvent) => e.ctrlKey || e.metaKey;
const plain = (e: KeyboardEvent) => !e.ctrlKey && !e.metaKey && !e.altKey;
// The numpad has its own commands (numpad-commands.ts): with NumLock off its keys arrive as
// Delete, Home, PageDown…, and must not delete or jump as those do.
const numpad = (e: KeyboardEvent) => e.code.startsWith('Numpad');
const key = (k: string, shift = false) => (e: KeyboardEvent) =>
  plain(e) && !numpad(e) && e.shiftKey === shift && e.key.toLowerCase() === k.toLowerCase();
const ctrlKey = (k: string, shift = false) => (e: KeyboardEvent) =>
  ctrl(e) && !e.altKey && e.shiftKey === shift && e.key.toLowerCase() === k;
const hasObject = (api: EditorApi) => api.selectedIndex >= 0;

function camera(id: string, label: string, k: string, shown = k): Command {
  return { id, label, shortcut: shown, viewOnly: true, keys: key(k), run: (api) => api.cameraKey(k) };
}

export const COMMANDS: readonly Command[] = [
  { id: 'new', label: 'New', shortcut: 'Ctrl+Alt+N', keys: (e) => ctrl(e) && e.altKey && e.key.toLowerCase() === 'n', run: (_, s) => s.newScene() },
  { id: 'open', label: 'Open…', shortcut: 'Ctrl+O', keys: ctrlKey('o'), run: (_, s) => s.open() },
  { id: 'import-model', label: 'Import model…', shortcut: 'Ctrl+I', keys: ctrlKey('i'), run: (_, s) => s.importModel() },
  { id: 'fit-imports', label: 'Fit imported models to 2 units', run: (a) => a.setFitImports(!a.fitImports), checked: (a) => a.fitImports },
  { id: 'save', label: 'Save', shortcut: 'Ctrl+S', keys: ctrlKey('s'), run: (_, s) => s.save() },
  { id: 'save-as', label: 'Save As…', shortcut: 'Ctrl+Shift+S', keys: ctrlKey('s', true), run: (_, s) => s.saveAs() },
  { id: 'export-glb', label: 'glTF (.glb)…', run: (_, s) => s.exportFile('glb') },
  { id: 'export-gltf', label: 'glTF as JSON (.gltf)…', run: (_, s) => s.exportFile('gltf') },
  { id: 'export-video', label: 'Video…', shortcut: 'Ctrl+Shift+E', keys: ctrlKey('e', true), run: (_, s) => s.exportFile('video') },
  { id: 'export-png', label: 'Image (PNG)…', run: (_, s) => s.exportFile('png') },
  { id: 'scene-settings', label: 'Scene settings…', run: (_, s) => s.showSceneSettings() },
  { id: 'export-json', label: 'Scene as JSON…', shortcut: 'Ctrl+E', keys: ctrlKey('e'), run: (_, s) => s.exportJson() },

  { id: 'undo', label: 'Undo', shortcut: 'Ctrl+Z', keys: ctrlKey('z'), run: (a) => a.undo(), enabled: (a) => a.canUndo },
  { id: 'redo', label: 'Redo', shortcut: 'Ctrl+Shift+Z', keys: (e) => ctrlKey('z', true)(e) || ctrlKey('y')(e), run: (a) => a.redo(), enabled: (a) => a.canRedo },
  { id: 'rename', label: 'Rename object', shortcut: 'F2', keys: key('F2'), run: (_, s) => s.startRename(), enabled: hasObject },
  { id: 'delete-object', label: 'Delete object', shortcut: 'Delete', keys: (e) => plain(e) && !e.shiftKey && e.code === 'Delete', run: (a) => a.deleteSelection(), enabled: hasObject },
  { id: 'duplicate', label: 'Duplicate', shortcut: 'Ctrl+D', keys: ctrlKey('d'), run: (a) => a.duplicate(), enabled: hasObject },
  // No keys: Ctrl+C and Ctrl+V arrive as the browser's copy and paste events (app/clipboard.ts),
  // which carry the clipboard; a keydown handler taking them would stop those events.
  { id: 'copy', label: 'Copy', shortcut: 'Ctrl+C', run: (_, s) => s.copy(), enabled: hasObject },
  { id: 'paste', label: 'Paste', shortcut: 'Ctrl+V', run: (_, s) => s.paste() },
  { id: 'fit-duration', label: 'Fit to duration…', run: (_, s) => s.showFitToDuration() },

  { id: 'add-cube', label: 'Cube', shortcut: 'Shift+C', keys: key('c', true), run: (a) => a.addObject('cube') },
  { id: 'add-sphere', label: 'Sphere', shortcut: 'Shift+S', keys: key('s', true), run: (a) => a.addObject('sphere') },
  { id: 'add-cone', label: 'Cone', shortcut: 'Shift+N', keys: key('n', true), run: (a) => a.addObject('cone') },
  { id: 'add-camera', label: 'Add camera', run: (a) => a.addCamera() },
  { id: 'add-key', label: 'Add keyframe', shortcut: 'I', keys: key('i'), run: (a) => a.addKeyframe(), enabled: hasObject },
  { id: 'delete-key', label: 'Delete keyframe', shortcut: 'Alt+I', keys: (e) => e.altKey && !ctrl(e) && e.key.toLowerCase() === 'i', run: (a) => a.deleteKeyframe(), enabled: hasObject },
  { id: 'scale-keys', label: 'Scale key times…', run: (_, s) => s.showScaleKeys(), enabled: (a) => a.selection.keys.length > 1 },
  { id: 'ease-linear', label: 'Ease selected keys: linear', run: (a) => a.setKeysEase('linear'), enabled: hasObject },
  { id: 'ease-smooth', label: 'Ease selected keys: smooth', run: (a) => a.setKeysEase('smooth'), enabled: hasObject },
  { id: 'prev-key', label: 'Previous keyframe', shortcut: 'Page Up', keys: key('PageUp'), run: (a) => a.selectKey(a.currentKey - 1), enabled: hasObject },
  { id: 'next-key', label: 'Next keyframe', shortcut: 'Page Down', keys: key('PageDown'), run: (a) => a.selectKey(a.currentKey + 1), enabled: hasObject },
  { id: 'translate', label: 'Translate mode', shortcut: 'W', keys: key('w'), run: (a) => a.setToolMode('translate'), checked: (a) => a.toolMode === 'translate' },
  { id: 'rotate', label: 'Rotate mode', shortcut: 'E', keys: key('e'), run: (a) => a.setToolMode('rotate'), checked: (a) => a.toolMode === 'rotate' },

  { id: 'play', label: 'Play', shortcut: 'L', keys: key('l'), run: (a) => a.play() },
  { id: 'toggle-play', label: 'Play / Pause', shortcut: 'Space', keys: key(' '), run: (a) => a.togglePlay() },
  { id: 'play-backward', label: 'Play backward', shortcut: 'J', keys: key('j'), run: (a) => a.playBackward() },
  { id: 'pause', label: 'Pause', shortcut: 'K', keys: key('k'), run: (a) => a.pause() },
  { id: 'stop', label: 'Stop', shortcut: 'S', keys: key('s'), run: (a) => a.stop() },
  { id: 'rewind', label: 'Rewind', shortcut: 'Shift+←', keys: key('ArrowLeft', true), run: (a) => a.rewind() },
  { id: 'forward', label: 'Forward', shortcut: 'Shift+→', keys: key('ArrowRight', true), run: (a) => a.forward() },
  { id: 'loop', label: 'Loop', shortcut: 'Shift+L', keys: key('l', true), run: (a) => a.setLoop(!a.loop), checked: (a) => a.loop },

  { id: 'show-active', label: 'Keyframes of the active object', run: (a) => a.setShowKeyframes('active'), checked: (a) => a.showKeyframes === 'active' },
  { id: 'show-all', label: 'Keyframes of all objects', run: (a) => a.setShowKeyframes('all'), checked: (a) => a.showKeyframes === 'all' },
  { id: 'show-none', label: 'No keyframes', run: (a) => a.setShowKeyframes('none'), checked: (a) => a.showKeyframes === 'none' },
  camera('view-front', 'Front view', '1'),
  camera('view-right', 'Right view', '2'),
  camera('view-back', 'Back view', '3'),
  camera('view-left', 'Left view', '4'),
  camera('tilt-up', 'Tilt up', '5'),
  camera('tilt-down', 'Tilt down', '6'),
  camera('view-level', 'Level view', '7'),
  camera('view-30', 'View from 30° above', '8'),
  camera('view-60', 'View from 60° above', '9'),
  camera('view-top', 'Top view', '0'),
  camera('move-left', 'Move camera left (−x)', 'ArrowLeft', '←'),
  camera('move-right', 'Move camera right (+x)', 'ArrowRight', '→'),
  camera('zoom-in', 'Zoom in', 'ArrowUp', '↑'),
  camera('zoom-out', 'Zoom out', 'ArrowDown', '↓'),
  camera('reset-view', 'Reset view', 'Home'),
  // F and Shift+F as in three's editor and Maya (Home is the thesis' reset view); numpad . as in Blender.
  { id: 'frame-selected', label: 'Frame selected', shortcut: 'F', keys: (e) => key('f')(e) || (plain(e) && e.code === 'NumpadDecimal'), run: (a) => a.frameSelected(), enabled: hasObject },
  { id: 'frame-all', label: 'Frame all', shortcut: 'Shift+F', keys: key('f', true), run: (a) => a.frameAll() },
  { id: 'frame-ticks', label: 'Show frame ticks', run: (a) => a.setFrameTicks(!a.frameTicks), checked: (a) => a.frameTicks },
  { id: 'below-ground', label: 'Allow camera below ground', run: (a) => a.setCameraBelowGround(!a.cameraBelowGround), checked: (a) => a.cameraBelowGround },
  { id: 'time-seconds', label: 'Seconds', run: (a) => a.setTimeDisplay('seconds'), checked: (a) => a.timeDisplay === 'seconds' },
  { id: 'time-frames', label: 'Frames', run: (a) => a.setTimeDisplay('frames'), checked: (a) => a.timeDisplay === 'frames' },
  { id: 'time-timecode', label: 'Timecode', run: (a) => a.setTimeDisplay('timecode'), checked: (a) => a.timeDisplay === 'timecode' },
  { id: 'colour-none', label: 'None', run: (a) => a.setPathColoring('none'), checked: (a) => a.pathColoring === 'none' },
  { id: 'colour-speed', label: 'Speed', run: (a) => a.setPathColoring('speed'), checked: (a) => a.pathColoring === 'speed' },
  { id: 'colour-acceleration', label: 'Acceleration', run: (a) => a.setPathColoring('acceleration'), checked: (a) => a.pathColoring === 'acceleration' },
  { id: 'wireframe', label: 'Wireframe', shortcut: 'Shift+Z', keys: key('z', true), run: (a) => a.setWireframe(!a.wireframe), checked: (a) => a.wireframe },
  // Taken before the browser's paste-as-plain-text (app.ts, capture phase): it works from a field.
  {
    id: 'focus-view', label: 'Focus 3D view', shortcut: 'Ctrl+Shift+V', keys: ctrlKey('v', true), run: (a) => a.focusView(),
    where: 'anywhere, text fields too (taken before the browser\'s paste as plain text, which it replaces)',
  },
  ...NUMPAD_COMMANDS,

  { id: 'manual', label: 'User manual', shortcut: 'F1', keys: key('F1'), run: (_, s) => s.showManual() },
  { id: 'shortcuts', label: 'Keyboard shortcuts', shortcut: '?', keys: (e) => plain(e) && e.key === '?', run: (_, s) => s.showShortcuts() },
  { id: 'about', label: 'About Inbetween', run: (_, s) => s.showAbout() },
];

export function command(id: string): Command {
  const c = COMMANDS.find((x) => x.id === id);
  if (!c) throw new Error(`unknown command ${id}`);
  return c;
}

/** Finds the command for a key press; camera keys only count when the 3D view has focus. */
export function commandForKey(e: KeyboardEvent, inView: boolean): Command | undefined {
  for (const c of COMMANDS) {
    if (!c.keys || !c.keys(e)) continue;
    if (c.viewOnly && !inView) continue;
    return c;
  }
  return undefined;
}
