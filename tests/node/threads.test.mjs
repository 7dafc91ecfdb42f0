// `--threads N` (cli/pool.mjs): the grid sampled in bands over worker_threads and
// assembled by bindings `Analysis` is the serial grid bit for bit (ConnectionField::from_rows
// places every value where the serial loop put it), so every pooled command must print the
// same bytes as --threads 1; and the pooled field itself equals the serial one (node build).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import path from 'node:path';
import { ROOT, cli, fails } from './helpers.mjs';

const same = (...args) => {
  const one = cli(...args, '--threads', '1');
  const two = cli(...args, '--threads', '2');
  assert.equal(one.code, 0, one.stderr);
  assert.equal(two.code, 0, two.stderr);
  assert.equal(two.stdout, one.stdout, `--threads 2 differs from --threads 1 for ${args.join(' ')}`);
  assert.equal(cli(...args).stdout, one.stdout, 'without --threads');
};

// Small grids keep the test fast; an odd m with two threads gives bands of unequal sizes.
test('height --threads 2 prints the bytes of --threads 1 (mpc frame: the gauge solve sees the same field)', () => {
  same('height', '--substrate', 'viscous', '--drag-ratio', '2', '--range', '8', '--grid', '13', '--frame', 'mpc');
});

test('predict and curve --threads 2 print the bytes of --threads 1 (nonlinear law)', () => {
  same('predict', '--substrate', 'granular-subsurface', '--amplitude', '5', '--grid', '9');
  same('curve', '--substrate', 'viscous', '--kind', 'offset', '--amplitude', '6', '--samples', '4', '--grid', '11');
});

test('sweep --threads 2 prints the bytes of --threads 1', () => {
  same('sweep', '--substrate', 'viscous', '--amplitudes', '2:6:2', '--grid', '11');
});

test('--threads is checked: a whole number, once, and only for the pooled commands', () => {
  assert.match(fails(2, 'predict', '--substrate', 'viscous', '--amplitude', '6', '--threads', '0'), /--threads: expected a whole number/);
  assert.match(fails(2, 'predict', '--substrate', 'viscous', '--amplitude', '6', '--threads', 'x'), /--threads/);
  assert.match(fails(2, 'version', '--threads', '2'), /does not take --threads/);
});

test('bands assembled by Analysis equal the serial height() grid bit for bit (node wasm)', () => {
  const g = createRequire(import.meta.url)(path.join(ROOT, 'pkg-node', 'geophase.js'));
  const params = { substrate: 'granular-subsurface', range: 6, grid: 7 };
  // No handedness: rows 3..7 are sampled, rows 0..3 are their mirror images.
  assert.deepEqual(Array.from(g.sampled_rows(params)), [3, 7]);
  assert.deepEqual(Array.from(g.sampled_rows({ substrate: 'sidewinding', range: 6, grid: 7 })), [0, 7]);
  const bands = [[5, 7], [3, 4], [4, 5]].map(([s, e]) => g.connection_rows(params, s, e));
  const pooled = new g.Analysis(params, bands).maps();
  const serial = g.height(params);
  for (const k of ['x', 'y', 'theta', 'residual']) {
    assert.deepEqual(Array.from(pooled[k]), Array.from(serial[k]), k); // deepEqual on numbers: Object.is per value
  }
  assert.deepEqual(pooled.solver, serial.solver);
  assert.throws(() => new g.Analysis(params, bands.slice(1)), /grid row 5 is missing/);
  assert.throws(() => new g.Analysis(params, [...bands, g.connection_rows(params, 0, 3)]), /grid row 0 is the mirror image of row 6/);
});

// Bare sidewinding at 1.5 waves has 38 ambiguous nodes on 21 × 21 over ±12 (the count the
// serial search finds; see crate/src/physics/ambiguity.rs): their flood's cold solves run in the
// pool (Assembly, www/assemble.js), in rounds split over the threads, and must give the same
// nodes, field and solver tally as the search done in one thread.
test('height with ambiguous nodes: --threads 2 prints the bytes of --threads 1 (flood in the pool)', () => {
  const args = ['height', '--substrate', 'sidewinding', '--waves', '1.5', '--grid', '21', '--range', '12'];
  same(...args);
  assert.equal(JSON.parse(cli(...args).stdout).ambiguous_nodes.length, 38);
});

test('Assembly with its cold solves fed in any split equals new Analysis (node wasm)', () => {
  const g = createRequire(import.meta.url)(path.join(ROOT, 'pkg-node', 'geophase.js'));
  const params = { substrate: 'sidewinding', waves: 1.5, range: 12, grid: 21 };
  const bands = [[11, 21], [0, 11]].map(([s, e]) => g.connection_rows(params, s, e));
  const serial = new g.Analysis(params, bands).maps();
  const assembly = new g.Assembly(params, bands);
  let rounds = 0;
  for (let nodes = assembly.pending(); nodes.length; nodes = assembly.pending()) {
    rounds++;
    const cut = Math.floor(nodes.length / 3);
    for (const part of [nodes.slice(cut), nodes.slice(0, cut)]) if (part.length) assembly.feed(g.cold_probes(params, part));
  }
  assert.ok(rounds >= 2, `the flood took ${rounds} rounds`);
  const pooled = assembly.finish().maps();
  assert.deepEqual(pooled.ambiguous_nodes, serial.ambiguous_nodes);
  assert.equal(serial.ambiguous_nodes.length, 38);
  assert.deepEqual(pooled.solver, serial.solver);
  for (const k of ['x', 'y', 'theta', 'residual']) assert.deepEqual(Array.from(pooled[k]), Array.from(serial[k]), k);
  const unfinished = new g.Assembly(params, bands);
  assert.throws(() => unfinished.finish(), /nodes of the ambiguity search have no cold solve/);
});
