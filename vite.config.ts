import { defineConfig } from 'vite';

export default defineConfig({
  server: { host: '127.0.0.1', port: 5173, strictPort: false },
  preview: { host: '127.0.0.1', port: 4173 },
  // export.html is the page `inbetween render` drives (src/export-page).
  build: { target: 'es2022', sourcemap: true, rollupOptions: { input: { main: 'index.html', export: 'export.html' } } },
});
