// Shared helpers of the CLI tests: run cli/geophase.mjs as a subprocess, exactly as a user would.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const CLI = path.join(ROOT, 'cli', 'geophase.mjs');

export function cli(...args) {
  const r = spawnSync(process.execPath, [CLI, ...args], { cwd: ROOT, encoding: 'utf8', timeout: 300_000 });
  if (r.error) throw r.error;
  return { code: r.status, stdout: r.stdout, stderr: r.stderr };
}
/** Run, expect exit 0, nothing on stderr, exactly one JSON document on stdout; return it. */
export function json(...args) {
  const r = cli(...args);
  assert.equal(r.code, 0, `exit ${r.code} for ${args.join(' ')}; stderr: ${r.stderr}`);
  assert.equal(r.stderr, '', 'nothing on stderr on success');
  return JSON.parse(r.stdout); // throws unless stdout is one JSON document
}
/** Run, expect exit `code` with exactly one stderr line and an empty stdout; return the line. */
export function fails(code, ...args) {
  const r = cli(...args);
  assert.equal(r.code, code, `expected exit ${code} for ${args.join(' ')}, got ${r.code}; stderr: ${r.stderr}`);
  assert.equal(r.stdout, '', 'nothing on stdout on error');
  const lines = r.stderr.split('\n').filter((l) => l !== '');
  assert.equal(lines.length, 1, `one stderr line, got: ${JSON.stringify(r.stderr)}`);
  assert.doesNotMatch(lines[0], /\bat .*:\d+:\d+|panicked|RuntimeError/, 'no stack or panic trace');
  return lines[0];
}
export const finite = (v) => typeof v === 'number' && Number.isFinite(v);
