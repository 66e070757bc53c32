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
    // A browser test that fails is run once more (vitest reports it as retried): one fresh-clone
    // run had "Open refuses a bad file" get no file chooser from Ctrl+O once (it passed in four runs
    // alone; cause not found, see its comment). A test that fails twice still fails the run.
    retry: 1,
    hookTimeout: 180_000,
  },
});
