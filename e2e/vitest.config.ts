// Browser tests: one Chromium at a time against `vite build` + `vite preview` (global-setup.ts).
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    root: fileURLToPath(new URL('..', import.meta.url)),
    include: ['e2e/**/*.e2e.test.ts'],
    globalSetup: ['e2e/global-setup.ts'],
    environment: 'node',
    pool: 'forks',
    maxWorkers: 1,
    fileParallelism: false,
    testTimeout: 90_000,
    // A browser test that fails is run once more (vitest reports it as retried). The two flakes it
    // was added for have been explained and fixed: Ctrl+O giving no file chooser (the page collected
    // the chooser's detached input: io/file-chooser.ts, e2e/file-chooser) and a gizmo drag moving the
    // key the wrong distance (the gizmo's plane as the last frame drew it: viewport/gizmo.ts,
    // e2e/manipulation). A test that fails twice still fails the run.
    retry: 1,
    hookTimeout: 180_000,
  },
});
