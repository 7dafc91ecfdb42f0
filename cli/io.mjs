// Input files and output shaping for the CLI.
import fs from 'node:fs';
import { InputError, shown } from './types.mjs';

function cannotRead(name, e) {
  const why = { ENOENT: 'no such file', EACCES: 'permission denied', EISDIR: 'is a directory' }[e.code] || e.message;
  return new InputError(`${shown(name)}: cannot read file (${why})`);
}

/** Bytes read from disk per chunk by readChunks. */
export const CHUNK_BYTES = 1 << 20;

/** Calls start(size) once, with the file's size in bytes (undefined for a pipe, a device or
 *  anything else that is not a regular file), then take(chunk) with the file's bytes,
 *  CHUNK_BYTES at a time (one buffer, reused: take must not keep the chunk), until the file
 *  ends or take returns false; so the file is never whole in memory and an endless stream
 *  (`/dev/zero`) is read only as long as take wants it. An InputError names the file when
 *  it cannot be read. */
export function readChunks(name, take, start = () => {}) {
  let fd;
  try {
    fd = fs.openSync(name, 'r');
  } catch (e) {
    throw cannotRead(name, e);
  }
  try {
    const stat = fs.fstatSync(fd);
    start(stat.isFile() ? stat.size : undefined);
    const buf = new Uint8Array(CHUNK_BYTES);
    for (;;) {
      let n;
      try {
        n = fs.readSync(fd, buf, 0, buf.length, null);
      } catch (e) {
        throw cannotRead(name, e);
      }
      if (n === 0 || take(buf.subarray(0, n)) === false) break;
    }
  } finally {
    fs.closeSync(fd);
  }
}

/** Reads the small text file given to --`flag` whole for the bindings (a gait polyline, a
 *  manifest): { name, text }, or an InputError naming the flag and the file, also when it
 *  is larger than `limit` bytes (the bindings' reader_limits().whole, a whole number of
 *  MiB), checked before the bytes are kept, or when its first bytes are binary (so an
 *  endless `/dev/zero` ends at once). */
export function readInput(flag, name, limit) {
  try {
    return { name, text: readCapped(name, limit) };
  } catch (e) {
    throw e instanceof InputError ? new InputError(`--${flag} ${e.message}`) : e;
  }
}

function readCapped(name, limit) {
  const parts = [];
  let held = 0;
  const over = () => new InputError(`${shown(name)}: more than ${limit / 2 ** 20} MiB, the most a file read whole may hold`);
  readChunks(name, (chunk) => {
    // NUL bytes in the first 8 kiB are binary, as the midline readers' probe says.
    if (held === 0 && chunk.subarray(0, 8192).includes(0)) throw new InputError(`${shown(name)} is binary data, not a text file`);
    held += chunk.length;
    if (held > limit) throw over();
    parts.push(Buffer.from(chunk));
  }, (size) => {
    if (size > limit) throw over();
  });
  return new TextDecoder().decode(Buffer.concat(parts));
}

/** Typed arrays -> arrays, Maps -> objects, recursively (so JSON.stringify sees plain data). */
export function plain(v) {
  if (ArrayBuffer.isView(v)) return Array.from(v);
  if (v instanceof Map) return Object.fromEntries([...v].map(([k, x]) => [k, plain(x)]));
  if (Array.isArray(v)) return v.map(plain);
  if (v && typeof v === 'object') return Object.fromEntries(Object.entries(v).map(([k, x]) => [k, plain(x)]));
  return v;
}

/** Row-major flat array of m*m -> m rows of m (row index i = w1 index). */
export function nest(flat, m) {
  const a = Array.from(flat);
  if (a.length !== m * m) throw new Error(`internal error: height grid has ${a.length} values, expected ${m}x${m}`);
  return Array.from({ length: m }, (_, i) => a.slice(i * m, (i + 1) * m));
}

/** Nests every m*m typed array of an object (recursively), keeping the axes flat. */
export function nestFields(obj, m) {
  const out = {};
  for (const [k, v] of Object.entries(obj)) {
    if (ArrayBuffer.isView(v) && v.length === m * m && k !== 'w1' && k !== 'w2') out[k] = nest(v, m);
    else if (v && typeof v === 'object' && !ArrayBuffer.isView(v) && !Array.isArray(v)) out[k] = nestFields(v, m);
    else out[k] = plain(v);
  }
  return out;
}

/** The bindings' chunked reader (`PcaReader`) with every file of `files` pushed into it, in
 *  chunks, so that no file is ever whole in memory; call its `report()` or `observe()`. */
export function readerOf(g, opts, files) {
  const reader = new g.PcaReader(opts);
  for (const name of files) {
    readChunks(name, (chunk) => reader.push(chunk), (size) => reader.begin(name, size));
    reader.end();
  }
  return reader;
}
