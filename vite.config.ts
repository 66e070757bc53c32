import { defineConfig, type Plugin } from 'vite';

/**
 * The page's CSP allows only style sheets from its own origin (index.html): the built app has one
 * CSS file and sets styles only through element.style, which CSP permits. The dev server injects
 * each CSS module as a <style> element (hot reload), so only there inline styles are allowed.
 */
const devInlineStyles: Plugin = {
  name: 'inbetween-dev-inline-styles',
  apply: 'serve',
  transformIndexHtml: (html) => html.replace("style-src 'self';", "style-src 'self' 'unsafe-inline';"),
};

/**
 * three's DRACOLoader and KTX2Loader name their default decoder files with `new URL('../libs/…',
 * import.meta.url)`, which Vite emits into the build whether they are used or not. The app always
 * gives both loaders files of its own choosing (src/viewport/model-decoders.ts: Draco's glTF build,
 * our patched Basis glue), so the defaults are never fetched: Draco's general build (its 719 kB
 * asm.js decoder, a 286 kB wasm and its wrapper) and three's own Basis glue, which makes functions
 * from strings. The build names them by a URL that cannot load instead; a loader left without a
 * path of ours would fail on it with its name, not fetch a file. e2e/bundle-decoders checks what
 * the build carries.
 */
const UNUSED_DECODER_DEFAULTS = /new URL\(\s*'(\.\.\/libs\/(?:draco\/(?:draco_decoder\.wasm|draco_wasm_wrapper\.js|draco_decoder\.js)|basis\/basis_transcoder\.(?:js|wasm)))',\s*import\.meta\.url\s*\)\.toString\(\)/g;
const dropUnusedDecoders: Plugin = {
  name: 'inbetween-drop-unused-decoders',
  apply: 'build',
  enforce: 'pre',
  transform(code, id) {
    if (!/[\\/]three[\\/]examples[\\/]jsm[\\/]loaders[\\/](?:DRACOLoader|KTX2Loader)\.js$/.test(id)) return null;
    return { code: code.replace(UNUSED_DECODER_DEFAULTS, (_, path: string) => JSON.stringify(`inbetween-not-bundled:${path}`)), map: null };
  },
};

export default defineConfig({
  plugins: [devInlineStyles, dropUnusedDecoders],
  server: { host: '127.0.0.1', port: 5173, strictPort: false },
  preview: { host: '127.0.0.1', port: 4173 },
  // export.html is the page `inbetween render` drives (src/export-page).
  build: { target: 'es2022', sourcemap: true, rollupOptions: { input: { main: 'index.html', export: 'export.html' } } },
});
