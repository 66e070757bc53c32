// The toolbar: add objects, translate/rotate mode, undo/redo and the player (thesis fig. 2.5).
import { command } from './commands.ts';
import { h } from './dom.ts';
import { icon } from './icons.ts';
import type { EditorApi, ShellApi } from './editor-api.ts';

interface Tool {
  readonly name: string;
  readonly icon: string;
  readonly commandId: string;
  readonly cls?: string;
}

const GROUPS: readonly (readonly Tool[])[] = [
  [
    { name: 'Add cube', icon: 'cube', commandId: 'add-cube', cls: 'cube' },
    { name: 'Add sphere', icon: 'sphere', commandId: 'add-sphere', cls: 'sphere' },
    { name: 'Add cone', icon: 'cone', commandId: 'add-cone', cls: 'cone' },
    { name: 'Add camera', icon: 'camera', commandId: 'add-camera', cls: 'camera' },
    { name: 'Import model', icon: 'model', commandId: 'import-model', cls: 'model' },
  ],
  [
    { name: 'Translate', icon: 'translate', commandId: 'translate' },
    { name: 'Rotate', icon: 'rotate', commandId: 'rotate' },
  ],
  [
    { name: 'Undo', icon: 'undo', commandId: 'undo' },
    { name: 'Redo', icon: 'redo', commandId: 'redo' },
  ],
  [
    { name: 'Rewind', icon: 'rewind', commandId: 'rewind' },
    { name: 'Play backward', icon: 'back', commandId: 'play-backward' },
    { name: 'Play', icon: 'play', commandId: 'play' },
    { name: 'Pause', icon: 'pause', commandId: 'pause' },
    { name: 'Stop', icon: 'stop', commandId: 'stop' },
    { name: 'Forward', icon: 'forward', commandId: 'forward' },
    { name: 'Loop', icon: 'loop', commandId: 'loop' },
  ],
];

export function createToolbar(root: HTMLElement, api: EditorApi, shell: ShellApi): void {
  root.setAttribute('role', 'toolbar');
  root.setAttribute('aria-label', 'Tools');
  const buttons = new Map<string, HTMLButtonElement>();
  for (const group of GROUPS) {
    const g = h('div', { class: 'tool-group' });
    for (const t of group) {
      const c = command(t.commandId);
      const b = h('button', {
        type: 'button', class: `tool ${t.cls ?? ''}`, 'aria-label': t.name,
        title: c.shortcut ? `${t.name} (${c.shortcut})` : t.name,
      }, icon(t.icon));
      b.addEventListener('click', () => c.run(api, shell));
      buttons.set(t.commandId, b);
      g.append(b);
    }
    root.append(g);
  }
  const refresh = () => {
    const state = api.playState;
    press(buttons.get('translate'), api.toolMode === 'translate');
    press(buttons.get('rotate'), api.toolMode === 'rotate');
    press(buttons.get('loop'), api.loop);
    buttons.get('play')?.classList.toggle('active', state === 'playing');
    buttons.get('play-backward')?.classList.toggle('active', state === 'playing-backward');
    buttons.get('pause')?.classList.toggle('active', state === 'paused');
    const undo = buttons.get('undo');
    const redo = buttons.get('redo');
    undo?.classList.toggle('dim', !api.canUndo);
    redo?.classList.toggle('dim', !api.canRedo);
  };
  api.onChange((c) => { if (c.player || c.view || c.history || c.doc) refresh(); });
  refresh();
}

function press(b: HTMLButtonElement | undefined, on: boolean): void {
  b?.setAttribute('aria-pressed', String(on));
}
