// Bounded memory in the CLI (crate/src/kinematics/midline/limits.rs, cli/io.mjs): endless
// streams, files over the limits and zip bombs end in exit 2 with the limit in the one stderr
// line, after reading only what it takes to know. The limits are read from the bindings
// (reader_limits), the one source the README's table describes.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawn, spawnSync } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { ROOT, fails } from './helpers.mjs';

const g = createRequire(import.meta.url)(path.join(ROOT, 'pkg-node', 'geophase.js'));
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'geophase-limits-'));

test('the limits come from the bindings, as the README says', () => {
  const l = g.reader_limits();
  assert.deepEqual(l, { whole: 512 * 2 ** 20, record: 16 * 2 ** 20, cells: 2 ** 26, points: 2 ** 24, samples: 2 ** 26, zip_ratio: 250 });
});

test('pca /dev/zero ends after its first chunk: binary data', () => {
  assert.equal(fails(2, 'pca', '/dev/zero'), 'geophase: /dev/zero is binary data, not a midline file');
});

test('a file read whole over the limit is refused from its size, before its bytes are read', () => {
  // A sparse 600 MiB file that starts as WCON: its size is known, so it is refused as soon as
  // the first 8 kiB say it is read whole (the rest of the file is never read).
  const file = path.join(tmp, 'huge.wcon');
  const head = '{"units":{"t":"s","x":"mm","y":"mm"},"data":[' + ' '.repeat(9000);
  fs.writeFileSync(file, head);
  fs.truncateSync(file, 600 * 2 ** 20);
  assert.equal(fails(2, 'pca', file), `geophase: ${file}: 600 MiB, more than 512 MiB, the most a file read whole (WCON, JSON, zip archives, HDF5) may hold (long CSV and DeepLabCut CSV are read as a stream)`);
});

test('a gait file over the limit is refused before it is read', () => {
  const file = path.join(tmp, 'gait.txt');
  fs.writeFileSync(file, '0 1\n1 0\n');
  fs.truncateSync(file, 513 * 2 ** 20);
  assert.equal(fails(2, 'gait-integral', '--substrate', 'viscous', '--gait', file), `geophase: --gait ${file}: more than 512 MiB, the most a file read whole may hold`);
});

test('an endless gait stream ends at once when binary, else at the limit', () => {
  assert.equal(fails(2, 'gait-integral', '--substrate', 'viscous', '--gait', '/dev/zero'), 'geophase: --gait /dev/zero is binary data, not a text file');
  // An endless text stream (a FIFO fed by `yes`) is read up to the limit, then refused.
  const fifo = path.join(tmp, 'endless');
  if (spawnSync('mkfifo', [fifo]).status !== 0) return;
  const writer = spawn('sh', ['-c', `yes '0 1' > '${fifo}'`], { stdio: 'ignore' });
  try {
    assert.equal(fails(2, 'gait-integral', '--substrate', 'viscous', '--gait', fifo), `geophase: --gait ${fifo}: more than 512 MiB, the most a file read whole may hold`);
  } finally {
    writer.kill();
  }
});

test('a zip bomb is refused before it inflates', () => {
  // 256 MiB of one CSV row deflate to ~250 kB (see tests/rust/kinematics/limits.rs for the
  // 2 GiB case): the archive's directory says the entry is over 250 times its compressed size.
  const script = `
import sys, zipfile
with zipfile.ZipFile(sys.argv[1], 'w', zipfile.ZIP_DEFLATED) as z:
    with z.open('rows.csv', 'w') as f:
        block = b'0,0,0,0\\n' * (1 << 17)
        for _ in range(256):
            f.write(block)
`;
  const file = path.join(tmp, 'bomb.zip');
  const r = spawnSync('python3', ['-c', script, file], { encoding: 'utf8' });
  assert.equal(r.status, 0, r.stderr);
  assert.ok(fs.statSync(file).size < 2 ** 20);
  assert.equal(fails(2, 'pca', file), `geophase: ${file}: zip entry \`rows.csv\` would inflate to 256 MiB, more than 250 times its compressed size (a zip bomb?)`);
});
