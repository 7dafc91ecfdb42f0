#!/usr/bin/env node
// Tiny static file server for www/ (no dependencies).
//   PORT  (default 8080; 0 picks a free port)   HOST (default 127.0.0.1)   ROOT (default www/)
// Prints "geophase: serving <dir> at http://HOST:PORT/" once listening; tests wait for that line.
//
// It sends validators (ETag from size and mtime, Last-Modified) and answers a matching
// If-None-Match / If-Modified-Since with 304, and sends text and wasm compressed (brotli, else
// gzip, as the client accepts): the precompressed `FILE.br` / `FILE.gz` beside a file when
// they are at least as new as it (`make dist` writes them at the highest levels), else
// compressed once in memory at a level fast enough for the first request (brotli 6, gzip 6).
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(process.env.ROOT || path.join(here, '..', 'www'));
const host = process.env.HOST || '127.0.0.1';
const port = Number.parseInt(process.env.PORT ?? '8080', 10);
if (!Number.isInteger(port) || port < 0 || port > 65535) {
  console.error(`serve: invalid PORT ${JSON.stringify(process.env.PORT)}`);
  process.exit(2);
}

const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.wasm': 'application/wasm',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.ico': 'image/x-icon',
  '.csv': 'text/csv; charset=utf-8',
  '.txt': 'text/plain; charset=utf-8',
  '.md': 'text/markdown; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.ts': 'text/plain; charset=utf-8',
};

/** Types worth compressing (images are compressed already). */
const COMPRESSIBLE = /^(text\/|application\/(json|wasm)|image\/svg)/;
const ENCODINGS = [['br', '.br', (b) => zlib.brotliCompressSync(b, { params: { [zlib.constants.BROTLI_PARAM_QUALITY]: 6 } })],
  ['gzip', '.gz', (b) => zlib.gzipSync(b, { level: 6 })]];
const memo = new Map(); // `${encoding} ${file} ${etag}` -> compressed bytes

/** The body to send for `file` and its encoding ('' = identity), by Accept-Encoding. */
function bodyOf(file, st, etag, type, accept) {
  if (!COMPRESSIBLE.test(type) || st.size < 512) return null;
  for (const [name, ext, compress] of ENCODINGS) {
    if (!new RegExp(`\\b${name}\\b`).test(accept)) continue;
    const pre = `${file}${ext}`;
    const pst = fs.statSync(pre, { throwIfNoEntry: false });
    if (pst?.isFile() && pst.mtimeMs >= st.mtimeMs) return { encoding: name, bytes: fs.readFileSync(pre) };
    const key = `${name} ${file} ${etag}`;
    if (!memo.has(key)) memo.set(key, compress(fs.readFileSync(file)));
    return { encoding: name, bytes: memo.get(key) };
  }
  return null;
}

const server = http.createServer((req, res) => {
  if (req.method !== 'GET' && req.method !== 'HEAD') {
    res.writeHead(405, { Allow: 'GET, HEAD' }).end();
    return;
  }
  let rel;
  try {
    rel = decodeURIComponent(new URL(req.url, 'http://x').pathname);
  } catch {
    res.writeHead(400).end('bad request');
    return;
  }
  let file = path.normalize(path.join(root, rel));
  if (file !== root && !file.startsWith(root + path.sep)) {
    res.writeHead(403).end('forbidden');
    return;
  }
  fs.stat(file, (err, st) => {
    if (!err && st.isDirectory()) {
      file = path.join(file, 'index.html');
      st = fs.existsSync(file) ? fs.statSync(file) : null;
    }
    if (err || !st || !st.isFile()) {
      res.writeHead(404, { 'Content-Type': 'text/plain; charset=utf-8' }).end(`not found: ${rel}`);
      return;
    }
    const type = MIME[path.extname(file).toLowerCase()] || 'application/octet-stream';
    const etag = `"${st.size.toString(16)}-${Math.floor(st.mtimeMs).toString(16)}"`;
    const lastModified = new Date(Math.floor(st.mtimeMs / 1000) * 1000).toUTCString();
    const common = {
      ETag: etag,
      'Last-Modified': lastModified,
      'Cache-Control': 'no-cache', // revalidate each time: a rebuilt wasm is never stale
      Vary: 'Accept-Encoding',
      'X-Content-Type-Options': 'nosniff',
    };
    const inm = req.headers['if-none-match'];
    const ims = Date.parse(req.headers['if-modified-since'] ?? '');
    if (inm ? inm.split(/\s*,\s*/).includes(etag) : ims >= Date.parse(lastModified)) {
      res.writeHead(304, common).end();
      return;
    }
    const body = bodyOf(file, st, etag, type, String(req.headers['accept-encoding'] ?? ''));
    res.writeHead(200, {
      ...common,
      'Content-Type': type,
      'Content-Length': body ? body.bytes.length : st.size,
      ...(body ? { 'Content-Encoding': body.encoding } : {}),
    });
    if (req.method === 'HEAD') res.end();
    else if (body) res.end(body.bytes);
    else fs.createReadStream(file).pipe(res);
  });
});

server.on('error', (e) => {
  console.error(`serve: ${e.code === 'EADDRINUSE' ? `port ${port} is in use (set PORT)` : e.message}`);
  process.exit(1);
});
server.listen(port, host, () => {
  const { port: actual } = server.address();
  console.log(`geophase: serving ${root} at http://${host}:${actual}/`);
});
for (const sig of ['SIGINT', 'SIGTERM']) process.on(sig, () => server.close(() => process.exit(0)));
