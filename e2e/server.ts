// Builds the app with Vite and serves the build with `vite preview` on 127.0.0.1 and a free port.
import { createServer } from 'node:net';
import { fileURLToPath } from 'node:url';
import { build, preview, type PreviewServer } from 'vite';

const root = fileURLToPath(new URL('..', import.meta.url));

export async function freePort(): Promise<number> {
  return new Promise((resolve, reject) => {
    const s = createServer();
    s.unref();
    s.on('error', reject);
    s.listen(0, '127.0.0.1', () => {
      const address = s.address();
      const port = typeof address === 'object' && address ? address.port : 0;
      s.close(() => resolve(port));
    });
  });
}

export interface Served {
  readonly url: string;
  close(): Promise<void>;
}

export async function buildAndServe(options: { skipBuild?: boolean } = {}): Promise<Served> {
  if (!options.skipBuild) await build({ root, logLevel: 'warn', build: { sourcemap: false, chunkSizeWarningLimit: 1500 } });
  const port = await freePort();
  const server: PreviewServer = await preview({ root, logLevel: 'warn', preview: { host: '127.0.0.1', port, strictPort: true } });
  return {
    url: `http://127.0.0.1:${port}/`,
    close: () => new Promise<void>((resolve) => server.httpServer.close(() => resolve())),
  };
}
