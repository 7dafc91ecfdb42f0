#!/usr/bin/env node
// `make dist`: writes the hostable site into DIST (default dist/). www/ is the site, exactly
// (the CLI and its node build live outside it, in cli/ and pkg-node/): dist/ is a copy of
// www/ with, beside every text or wasm file of 512 bytes or more, its gzip (level 9) and
// brotli (quality 11) copies, FILE.gz and FILE.br, for a server that sends precompressed files
// (scripts/serve.mjs does: ROOT=dist node scripts/serve.mjs). Prints each file with its sizes
// and the totals; refuses a www/ that holds what only node uses.
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const www = path.join(root, 'www');
const dist = path.resolve(root, process.env.DIST || 'dist');

/** Paths under www/ (with '/') that would mean the site ships something of node's. */
const NOT_SITE = [/^cli\//, /^pkg-node\//, /\.mjs$/, /(^|\/)package\.json$/, /\.d\.ts$/];
const COMPRESS = /\.(html|js|mjs|css|json|wasm|svg|txt|csv)$/;

if (!fs.existsSync(path.join(www, 'pkg', 'geophase_bg.wasm'))) {
  console.error('dist: www/pkg/geophase_bg.wasm is missing (run `make build`)');
  process.exit(1);
}
fs.rmSync(dist, { recursive: true, force: true });

const rows = [];
function walk(dir) {
  for (const entry of fs.readdirSync(dir, { withFileTypes: true })) {
    const abs = path.join(dir, entry.name);
    const rel = path.relative(www, abs).split(path.sep).join('/');
    if (NOT_SITE.some((re) => re.test(rel + (entry.isDirectory() ? '/' : '')))) {
      console.error(`dist: www/${rel} is not part of the site (the CLI and its wasm build belong outside www/)`);
      process.exit(1);
    }
    if (entry.isDirectory()) walk(abs);
    else if (entry.isFile()) copy(abs, rel);
  }
}

function copy(abs, rel) {
  const out = path.join(dist, rel);
  fs.mkdirSync(path.dirname(out), { recursive: true });
  const bytes = fs.readFileSync(abs);
  fs.writeFileSync(out, bytes);
  const row = { rel, size: bytes.length, gz: null, br: null };
  if (COMPRESS.test(rel) && bytes.length >= 512) {
    const gz = zlib.gzipSync(bytes, { level: 9 });
    const br = zlib.brotliCompressSync(bytes, {
      params: { [zlib.constants.BROTLI_PARAM_QUALITY]: 11, [zlib.constants.BROTLI_PARAM_SIZE_HINT]: bytes.length },
    });
    fs.writeFileSync(`${out}.gz`, gz);
    fs.writeFileSync(`${out}.br`, br);
    row.gz = gz.length;
    row.br = br.length;
  }
  rows.push(row);
}

walk(www);
const sum = (k) => rows.reduce((a, r) => a + (r[k] ?? r.size), 0);
for (const r of rows) console.log(`${r.rel.padEnd(28)} ${String(r.size).padStart(9)}${r.br ? `  gz ${String(r.gz).padStart(8)}  br ${String(r.br).padStart(8)}` : ''}`);
console.log(`dist: ${rows.length} files in ${path.relative(root, dist) || '.'}: ${sum('size')} bytes, ${sum('gz')} gzip, ${sum('br')} brotli`);
