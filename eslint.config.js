// Lint is part of `npm test`. The import rules below keep the layers honest (docs/architecture.md):
// core imports nothing of ours and no three.js; viewport builds on core only; io on core and
// viewport, with no three.js of its own (what it renders goes through the viewport); ui may use
// viewport and io; app wires everything. three.js is imported in src/viewport only (tests aside). The TypeScript files also get typescript-eslint's
// recommended-type-checked rules, which read the TypeScript program (tsconfig.json): a promise
// nobody awaits or handles loses its error without a word, an `any` from JSON.parse spreads
// unchecked, an assertion that changes nothing hides the real type. Hot loops read typed arrays
// with `!` (noUncheckedIndexedAccess), never `as number`: one spelling for "this index exists".
import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import globals from 'globals';

const layer = (files, forbidden, message) => ({
  files,
  ignores: ['**/*.test.ts'],
  rules: {
    'no-restricted-imports': ['error', { patterns: forbidden.map((group) => ({ group: [group], message })) }],
  },
});

export default tseslint.config(
  // src/viewport/vendor: third-party files as generated (vendor/basis/README.md), not our code.
  { ignores: ['dist/**', 'node_modules/**', 'test-results/**', 'src/viewport/vendor/**'] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
    rules: {
      'no-eval': 'error',
      'no-implied-eval': 'error',
      'no-new-func': 'error',
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
    },
  },
  ...tseslint.configs.recommendedTypeCheckedOnly.map((config) => ({ ...config, files: ['**/*.ts'] })),
  {
    files: ['**/*.ts'],
    languageOptions: { parserOptions: { projectService: true, tsconfigRootDir: import.meta.dirname } },
  },
  layer(['src/core/**/*.ts'], ['three', 'three/*', '**/viewport/**', '**/ui/**', '**/io/**', '**/app/**', '**/cli/**', 'node:*'],
    'src/core is pure TypeScript: no three.js, no DOM, no Node, nothing outside core.'),
  layer(['src/viewport/**/*.ts'], ['**/ui/**', '**/io/**', '**/app/**', '**/cli/**'],
    'viewport builds on core only.'),
  layer(['src/io/**/*.ts'], ['three', 'three/*', '**/ui/**', '**/app/**', '**/cli/**'],
    'io builds on core (and viewport for rendering) only; no three.js: what it renders goes through src/viewport.'),
  layer(['src/ui/**/*.ts'], ['three', 'three/*', '**/app/**', '**/cli/**'],
    'ui must not import app or cli, nor three.js (three.js lives in src/viewport).'),
  layer(['src/app/**/*.ts', 'src/cli/**/*.ts', 'src/export-page/**/*.ts', 'src/main.ts'], ['three', 'three/*'],
    'three.js lives in src/viewport: app, the command line and the export page reach it through the viewport.'),
);
