// The named choices of the `pca` options format, head and lambda_s_mode: the bindings list
// them from the Rust enums (`pca_choices`), the CLI's flags and help and the page's format
// select offer exactly those names, and a name outside them is refused with one message
// naming the option, through the CLI (exit 2) and through the bindings.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import { ROOT, cli, fails } from './helpers.mjs';

const g = createRequire(import.meta.url)(path.join(ROOT, 'pkg-node', 'geophase.js'));
const WAVE = 'frame,point,x,y\n' + [0, 1].flatMap((f) => [0, 1, 2, 3, 4, 5].map((p) => `${f},${p},${p},${Math.sin(p + f)}`)).join('\n');

test('pca_choices lists the enums\' names in the order users see them', () => {
  assert.deepEqual(g.pca_choices(), {
    format: ['auto', 'csv', 'wcon', 'dlc', 'json'],
    head: ['first', 'last', 'auto'],
    lambda_s_mode: ['auto', 'zero_crossings', 'waves', 'user'],
  });
});

test('the CLI offers the listed names in --help and refuses others naming the flag', () => {
  const help = cli('--help').stdout;
  for (const [flag, key] of [['format', 'format'], ['head', 'head'], ['lambda-s-mode', 'lambda_s_mode']]) {
    const names = g.pca_choices()[key];
    assert.ok(help.includes(`--${flag} ${names.join('|')}`), `--${flag} in --help`);
    assert.equal(fails(2, 'pca', 'x.csv', `--${flag}`, 'bogus'), `geophase: invalid value for --${flag}: "bogus" (one of ${names.join('|')})`);
  }
});

test('the bindings refuse a name outside the choices with the option and the choices', () => {
  const files = [{ name: 'w.csv', text: WAVE }];
  const message = (opts) => {
    try {
      g.pca(files, opts);
    } catch (e) {
      return e.message;
    }
    return assert.fail(`accepted ${JSON.stringify(opts)}`);
  };
  assert.equal(message({ format: 'xls' }), 'invalid parameter `format`: unknown format `xls` (expected auto, csv, wcon, dlc or json)');
  assert.equal(message({ head: 'middle' }), 'invalid parameter `head`: `middle` is not first, last or auto');
  assert.equal(message({ lambda_s_mode: 'often' }), 'invalid parameter `lambda_s_mode`: unknown mode `often` (auto, zero_crossings, waves, user)');
});

test('the page\'s format select offers exactly the listed formats', () => {
  const html = fs.readFileSync(path.join(ROOT, 'www', 'index.html'), 'utf8');
  const select = html.match(/<select id="format"[^>]*>([\s\S]*?)<\/select>/);
  assert.ok(select, 'the format select in index.html');
  const values = [...select[1].matchAll(/<option value="([^"]*)"/g)].map((m) => m[1]);
  assert.deepEqual(values, g.pca_choices().format);
});
