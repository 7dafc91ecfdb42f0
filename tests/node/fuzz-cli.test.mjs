// The CLI flag fuzzer (scripts/fuzz-cli.mjs) in the test command: every command line it ever
// failed on (fuzz/cli-regressions.json) keeps the contract now, and a short seeded run finds
// nothing (the documented run is `node scripts/fuzz-cli.mjs 1000000`).
import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { ROOT } from './helpers.mjs';
import { execute, throughCli, fuzz, FUZZ_DIR } from '../../scripts/fuzz-cli.mjs';

const CORPUS = JSON.parse(fs.readFileSync(path.join(ROOT, 'fuzz', 'cli-regressions.json'), 'utf8')).cases;
const argvOf = (c) => c.argv.map((a) => a.replaceAll('@TMP@', FUZZ_DIR));

after(() => fs.rmSync(FUZZ_DIR, { recursive: true, force: true }));

test('every command line of the regression corpus keeps the contract (check and the real path)', async () => {
  assert.ok(CORPUS.length >= 15);
  for (const c of CORPUS) {
    const argv = argvOf(c);
    const outcome = execute(argv);
    assert.equal(outcome.reason ?? null, null, `${JSON.stringify(argv)} (${c.found}): ${outcome.message}`);
    assert.equal(await throughCli(argv, !outcome.accepted), null, `${JSON.stringify(argv)} through the CLI`);
  }
});

test('the regression corpus is refused naming what is wrong', () => {
  const message = (i) => execute(argvOf(CORPUS[i])).message;
  // Counts beyond 2^53 are refused by the parser, which names the flag.
  // The grid's real range, 5..401 (shape/grid.rs GRID_NODES via the bindings' analysis_options).
  assert.match(message(0), /^invalid value for --grid: 18446744073709551616 \(must be an integer in 5\.\.401\)$/);
  // A value with a newline is quoted, so the message stays one line.
  assert.match(message(1), /^invalid value for --segments: "5\\n" \(must be in \[8, 2000\]/);
  // An amplitude whose grid (1.2 × amplitude) overflows is refused for `amplitude`, not as a NaN shape.
  assert.match(message(10), /^invalid parameter `amplitude`: 1e308 is beyond a grid of 1\.2 × it/);
  // A gait beyond the given range is refused before anything is sampled.
  assert.match(message(11), /`amplitude` 8 reaches beyond the grid \[-4, 4\]²; enlarge `range`/);
  // serde's type errors name the key.
  // (--vary sets whole values as integers.)
  assert.match(message(12), /^invalid parameter `preset`: invalid type: integer `1`, expected a string$/);
  assert.match(message(14), /^invalid parameter `gait`: `NaN` is not a finite number$/);
});

test('a short seeded run finds no crash and no message that breaks the contract', async () => {
  const failures = [];
  const stats = await fuzz({ runs: 20_000, seed: 11, sample: 200, onFailure: (f) => failures.push(f) });
  assert.deepEqual(failures, []);
  assert.equal(stats.runs, 20_000);
  // Both outcomes are reached, and some lines went through the CLI's real path.
  assert.ok(stats.accepted > 1000 && stats.refused > 1000, JSON.stringify(stats));
  assert.ok(stats.sampled > 20, JSON.stringify(stats));
});
