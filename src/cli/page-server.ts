// The loopback web server of one `inbetween render`: serves the built export page on 127.0.0.1 at
// a free port and takes the page's output (the finished video, or one PNG per frame) by POST.
// It listens only on loopback and closes with the command.
import { readFile } from 'node:fs/promises';
import { createServer, type IncomingMessage, type ServerResponse } from 'node:http';
import { extname, join, normalize, sep } from 'node:path';
import { FRAME_PATH, VIDEO_PATH } from '../export-page/job.ts';

const TYPES: Readonly<Record<string, string>> = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.css': 'text/css', '.json': 'application/json',
  '.wasm': 'application/wasm', '.svg': 'image/svg+xml', '.png': 'image/png',
};

export interface PageOutput {
  /** The whole video; throws (the page is told) when it cannot be written. */
  video(bytes: Buffer): void;
  frame(index: number, bytes: Buffer): void;
}

export interface PageServer {
  readonly url: string;
  close(): Promise<void>;
}

function body(request: IncomingMessage): Promise<Buffer> {
  return new Promise((resolve, reject) => {
    const chunks: Buffer[] = [];
    request.on('data', (c: Buffer) => chunks.push(c));
    request.on('end', () => resolve(Buffer.concat(chunks)));
    request.on('error', reject);
  });
}

async function handle(dir: string, output: PageOutput, request: IncomingMessage, response: ServerResponse): Promise<void> {
  const path = decodeURIComponent(new URL(request.url ?? '/', 'http://127.0.0.1').pathname);
  if (request.method === 'POST') {
    const bytes = await body(request);
    if (path === VIDEO_PATH) output.video(bytes);
    else if (path.startsWith(FRAME_PATH) && /^\d+$/.test(path.slice(FRAME_PATH.length))) output.frame(Number(path.slice(FRAME_PATH.length)), bytes);
    else return void response.writeHead(404).end('no such output');
    return void response.writeHead(204).end();
  }
  const file = normalize(join(dir, path === '/' ? 'export.html' : path));
  if (!file.startsWith(dir + sep)) return void response.writeHead(403).end();
  try {
    const bytes = await readFile(file);
    response.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' }).end(bytes);
  } catch {
    response.writeHead(404).end('not found');
  }
}

export function servePage(dir: string, output: PageOutput): Promise<PageServer> {
  const server = createServer((request, response) => {
    handle(dir, output, request, response).catch((e: unknown) => {
      if (!response.headersSent) response.writeHead(500);
      response.end(e instanceof Error ? e.message : String(e));
    });
  });
  return new Promise((resolve, reject) => {
    server.on('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const address = server.address();
      const port = typeof address === 'object' && address ? address.port : 0;
      let closed: Promise<void> | undefined;
      resolve({
        url: `http://127.0.0.1:${port}/`,
        close: () => (closed ??= new Promise<void>((done) => {
          server.closeAllConnections();
          server.close(() => done());
        })),
      });
    });
  });
}
