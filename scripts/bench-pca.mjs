// PCA of 10⁵ frames × 100 points from a CSV file on disk, through the CLI as a user runs it
// (`node cli/geophase.mjs pca FILE`: the file read in chunks into the wasm), in a fresh
// process measured by /usr/bin/time: CPU time (user + system; the machine is shared, so wall
// time measures the other tenants) and peak resident memory. Run `make build` first.
//
//   node scripts/bench-pca.mjs                       # this checkout's CLI
//   GEOPHASE_CLI=/old/cli/geophase.mjs node scripts/bench-pca.mjs   # another build, same file
//   GEOPHASE_PCA_FRAMES=20000 node scripts/bench-pca.mjs            # a smaller file
//
// The file is the synthetic example (4 trials, 100 raw points per frame, the example's
// defaults otherwise: crate/src/kinematics/synthetic.rs), written once to the temp folder.
import { spawnSync } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

const require = createRequire(import.meta.url);
const root = path.resolve(path.dirname(new URL(import.meta.url).pathname), '..');
const frames = Number(process.env.GEOPHASE_PCA_FRAMES ?? 100000);
const cli = process.env.GEOPHASE_CLI ?? path.join(root, 'cli/geophase.mjs');
const file = path.join(os.tmpdir(), `geophase-bench-pca-${frames}x100.csv`);

if (!fs.existsSync(file)) {
  const g = require(path.join(root, 'pkg-node/geophase.js'));
  // One trial at a time (seeds 1-4), so that the generator never holds the whole text.
  const out = fs.openSync(`${file}.tmp`, 'w');
  fs.writeSync(out, 'trial,frame,point,x,y\n');
  for (let t = 1; t <= 4; t++) {
    const csv = g.example_csv({ trials: 1, frames: frames / 4, points: 100, seed: t });
    fs.writeSync(out, csv.slice(csv.indexOf('\n') + 1).replace(/^1,/gm, `${t},`));
  }
  fs.closeSync(out);
  fs.renameSync(`${file}.tmp`, file);
}
const mb = fs.statSync(file).size / 2 ** 20;
const r = spawnSync('/usr/bin/time', ['-f', 'TIME %U %S %M', process.execPath, cli, 'pca', file], {
  stdio: ['ignore', 'pipe', 'pipe'], maxBuffer: 1 << 26, encoding: 'utf8',
});
const m = /TIME ([\d.]+) ([\d.]+) (\d+)/.exec(r.stderr);
if (r.status !== 0 || !m) {
  console.error(`[bench-pca] ${cli} failed (exit ${r.status}): ${r.stderr}`);
  process.exit(1);
}
const report = JSON.parse(r.stdout);
const cpu = Number(m[1]) + Number(m[2]);
console.log(`[bench-pca] ${cli}`);
console.log(`[bench-pca] pca of ${frames} frames x 100 points, ${mb.toFixed(0)} MiB of CSV: ` +
  `${cpu.toFixed(2)} s cpu (user ${m[1]} + sys ${m[2]}), peak RSS ${(Number(m[3]) / 1024).toFixed(0)} MiB, ` +
  `${report.frames_used} frames used`);
