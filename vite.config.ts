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

export default defineConfig({
  plugins: [devInlineStyles],
  server: { host: '127.0.0.1', port: 5173, strictPort: false },
  preview: { host: '127.0.0.1', port: 4173 },
  // export.html is the page `inbetween render` drives (src/export-page).
  build: { target: 'es2022', sourcemap: true, rollupOptions: { input: { main: 'index.html', export: 'export.html' } } },
});
