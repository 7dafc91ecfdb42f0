// The substrate catalogue and the preset merge through the CLI: explicit flags always win
// (even at a default), and the `substrates` command is the catalogue the help is built from.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { json, fails, cli, ROOT } from './helpers.mjs';

const FAST = ['--grid', '11', '--steps', '60'];

test('--preset c-elegans --waves 1 equals the explicit viscous run with one wave', () => {
  // The preset has 0.73 waves; an explicit --waves 1 must win although 1 is the default.
  const preset = json('predict', '--preset', 'c-elegans', '--waves', '1', ...FAST);
  const explicit = json('predict', '--substrate', 'viscous', '--drag-ratio', '1.5', '--waves', '1', '--amplitude', '7.9', ...FAST);
  assert.deepEqual(preset, explicit);
  const own = json('predict', '--preset', 'c-elegans', ...FAST);
  assert.notEqual(own.rft.dx, preset.rft.dx, '0.73 waves differ from 1 wave');
});

test('--preset sidewinder --substrate viscous runs in viscous fluid', () => {
  const mixed = json('predict', '--preset', 'sidewinder', '--substrate', 'viscous', ...FAST);
  const viscous = json('predict', '--substrate', 'viscous', '--waves', '1.5', '--amplitude', '8.2', ...FAST);
  assert.deepEqual(mixed, viscous);
});

test('substrates lists every law with documented, in-range defaults, and --help shows them', () => {
  const cat = json('substrates');
  assert.deepEqual(cat.substrates.map((s) => s.name), ['viscous', 'granular-subsurface', 'granular-surface', 'coulomb', 'sidewinding']);
  const help = cli('--help').stdout;
  for (const s of cat.substrates) {
    for (const p of s.params) {
      assert.ok(p.default >= p.min && p.default <= p.max, `${s.name}.${p.key}`);
      assert.ok(help.includes(`--${p.key.replace(/_/g, '-')} `) && help.includes(`default ${p.default}`), `${p.key} in --help`);
    }
  }
});

test('values outside the physical range are refused naming the flag or parameter', () => {
  assert.match(fails(2, 'predict', '--substrate', 'granular-subsurface', '--depth', '1e308', '--amplitude', '5', '--grid', '11'), /--depth.*\(0, 100\] cm/);
  assert.match(fails(2, 'predict', '--substrate', 'viscous', '--waves', '1e6', '--amplitude', '5'), /--waves/);
  // 20 cm is a burial depth, not a track depth: the surface law's own range refuses it.
  assert.match(fails(2, 'predict', '--substrate', 'granular-surface', '--depth', '20', '--amplitude', '5', '--grid', '11'), /--depth: 20 \(must be in \(0, 10\] cm/);
  assert.match(fails(2, 'predict', '--substrate', 'viscous', '--waves', '4', '--segments', '20', '--amplitude', '5'), /8 per wave/);
});

// A real DeepLabCut network output (../shared/data README): every one of its 12 frames has a
// point below DLC's default pcutoff, so a read at the default is refused with the count.
const DLC = path.join(ROOT, '..', 'shared', 'data', 'dlc_format_examples', 'reachingvideo1shortDLC_resnet50_TESTNov4shuffle1_10.csv');

test('the catalogue\'s min_likelihood is the threshold pca reads DeepLabCut files with, and its range the one it checks', { skip: !fs.existsSync(DLC) && `shared data not found at ${DLC}` }, () => {
  const spec = json('substrates').min_likelihood;
  assert.equal(spec.key, 'min_likelihood');
  assert.ok(spec.default >= spec.min && spec.default <= spec.max && !spec.min_exclusive);
  assert.ok(cli('--help').stdout.includes(`default ${spec.default})`), '--min-likelihood in --help shows the default');
  const unflagged = fails(2, 'pca', DLC);
  assert.match(unflagged, new RegExp(`below min_likelihood ${spec.default} `));
  assert.equal(fails(2, 'pca', DLC, '--min-likelihood', String(spec.default)), unflagged, 'no flag reads at the catalogue default');
  assert.equal(json('pca', DLC, '--min-likelihood', String(spec.min)).points_dropped_low_likelihood, 0, 'the lowest threshold keeps every point');
  assert.match(fails(2, 'pca', DLC, '--min-likelihood', String(spec.max + 0.5)), new RegExp(`must be in \\[${spec.min}, ${spec.max}\\]`));
});
