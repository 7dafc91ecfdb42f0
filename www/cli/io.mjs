// Input files and output shaping for the CLI.
import fs from 'node:fs';
import { InputError, shown } from './types.mjs';

function readOrExplain(name, encoding) {
  try {
    return fs.readFileSync(name, encoding);
  } catch (e) {
    const why = { ENOENT: 'no such file', EACCES: 'permission denied', EISDIR: 'is a directory' }[e.code] || e.message;
    throw new InputError(`${shown(name)}: cannot read file (${why})`);
  }
}

/** Reads a text file for the bindings: { name, text }, or an InputError naming the file. */
export function readInput(name) {
  return { name, text: readOrExplain(name, 'utf8') };
}

/** Reads a file's raw bytes for the bindings: { name, bytes } (a Uint8Array, so that the core
 *  sees zip archives and binary files as they are), or an InputError naming the file. */
export function readBytes(name) {
  const buf = readOrExplain(name);
  return { name, bytes: new Uint8Array(buf.buffer, buf.byteOffset, buf.byteLength) };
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
