// The toolbar: add objects, translate/rotate mode, undo/redo and the player (thesis fig. 2.5).
import { command } from './commands.ts';
import { h } from './dom.ts';
import type { EditorApi } from './editor-api.ts';

interface Tool {
  readonly name: string;
  readonly icon: string;
  readonly commandId: string;
  readonly cls?: string;
}

const GROUPS: readonly (readonly Tool[])[] = [
  [
    { name: 'Add cube', icon: '■', commandId: 'add-cube', cls: 'cube' },
    { name: 'Add sphere', icon: '●', commandId: 'add-sphere', cls: 'sphere' },
    { name: 'Add cone', icon: '▲', commandId: 'add-cone', cls: 'cone' },
  ],
  [
    { name: 'Translate', icon: '✥', commandId: 'translate' },
    { name: 'Rotate', icon: '⟳', commandId: 'rotate' },
  ],
  [
    { name: 'Undo', icon: '↶', commandId: 'undo' },
    { name: 'Redo', icon: '↷', commandId: 'redo' },
  ],
  [
    { name: 'Rewind', icon: '⏮', commandId: 'rewind' },
    { name: 'Play backward', icon: '◀', commandId: 'play-backward' },
    { name: 'Play', icon: '▶', commandId: 'play' },
    { name: 'Pause', icon: '⏸', commandId: 'pause' },
    { name: 'Stop', icon: '⏹', commandId: 'stop' },
    { name: 'Forward', icon: '⏭', commandId: 'forward' },
    { name: 'Loop', icon: '🔁', commandId: 'loop' },
  ],
];

export function createToolbar(root: HTMLElement, api: EditorApi): void {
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
      }, h('span', { 'aria-hidden': 'true' }, t.icon));
      b.addEventListener('click', () => c.run(api));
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
