// The node pick list of the data panel, in headless Chromium (playwright-core): a file that
// names its points lists them in the file's order, and a pick gives the PCA the CLI gives with
// --nodes on the same file. The reference is the CLI run here (the node build of the same
// wasm), so page and CLI must agree exactly (integer counts, the same body length to the last
// bit). The file is SLEAP's fly (24 nodes: head, neck, thorax, abdomen, wings and legs), whose
// body axis is the pick head, neck, thorax, abdomen. Needs `make build` and ../shared/data.
// Run: node --test tests/e2e/nodes.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchChromium, settled, startServer } from './browser.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const DATA = path.join(ROOT, '..', 'shared', 'data');
const FLY = path.join(DATA, 'hdf5_examples', 'sleap_centered_pair_standard.analysis.h5');
const MOUSE = path.join(DATA, 'dlc_format_examples', 'CollectedData_Pranav.csv');
const skip = [FLY, MOUSE].every((f) => fs.existsSync(f)) ? false : `shared data not found under ${DATA}`;
const AXIS = ['head', 'neck', 'thorax', 'abdomen'];
const SETTLE_MS = 240_000;

let server;
let browser;
let page;
const pageErrors = [];

function cli(...args) {
  const r = spawnSync(process.execPath, [path.join(ROOT, 'cli', 'geophase.mjs'), ...args], { encoding: 'utf8' });
  assert.equal(r.status, 0, r.stderr);
  return JSON.parse(r.stdout);
}

const settle = () => settled(page, SETTLE_MS);

/** Runs `fn` and waits until the jobs it started have ended. */
async function act(fn) {
  const started = await page.evaluate(() => Number(document.body.dataset.started));
  await fn();
  return settled(page, SETTLE_MS, started + 1);
}

/** The list the page shows (name and checked, in order), and what the PCA on screen used. */
const shown = () => page.evaluate(() => ({
  hidden: document.getElementById('nodes-picker').hidden,
  list: [...document.querySelectorAll('#nodes-list input')].map((b) => [b.value, b.checked]),
  used: document.getElementById('nodes-used').textContent,
  frames_used: Number(document.getElementById('frames-used').dataset.value),
  body_length: Number(document.getElementById('body-length').dataset.value),
}));

before(async () => {
  if (skip) return;
  let url;
  ({ child: server, url } = await startServer(ROOT));
  browser = await launchChromium();
  page = await (await browser.newContext({ viewport: { width: 1280, height: 800 } })).newPage();
  page.on('pageerror', (e) => pageErrors.push(String(e)));
  await page.goto(url);
  assert.equal((await settle()).state, 'idle');
  assert.equal((await shown()).hidden, true, 'the built-in example names no nodes: no list');
});

after(async () => {
  await browser?.close();
  server?.kill();
});

test('a file that names its nodes lists them in its order, all checked', { skip }, async () => {
  assert.equal((await act(() => page.setInputFiles('#file-input', FLY))).state, 'idle');
  const nodes = cli('pca', FLY).sources[0].nodes;
  assert.equal(nodes.length, 24);
  const s = await shown();
  assert.equal(s.hidden, false);
  assert.deepEqual(s.list, nodes.map((n) => [n, true]));
  assert.equal(s.used, `midline: ${nodes.join(' → ')}`);
});

test('a pick gives the PCA of --nodes, and the list stays whole', { skip }, async () => {
  await page.click('#nodes-none');
  for (const n of AXIS) await page.check(`#nodes-list input[value="${n}"]`);
  assert.equal((await act(() => page.click('#nodes-apply'))).state, 'idle');
  const ref = cli('pca', FLY, '--nodes', AXIS.join(','));
  const s = await shown();
  assert.deepEqual({ frames_used: s.frames_used, body_length: s.body_length }, { frames_used: ref.frames_used, body_length: ref.body_length });
  assert.equal(s.used, `midline: ${AXIS.join(' → ')}`);
  assert.equal(s.list.length, 24);
  assert.deepEqual(s.list.filter(([, on]) => on).map(([n]) => n), AXIS);
  // The pick changes the result: the whole fly is not its body axis.
  assert.notEqual(cli('pca', FLY).body_length, ref.body_length);
});

test('new files replace the list with their own nodes', { skip }, async () => {
  assert.equal((await act(() => page.setInputFiles('#file-input', MOUSE))).state, 'idle');
  const nodes = cli('pca', MOUSE).sources[0].nodes;
  const s = await shown();
  assert.deepEqual(s.list, nodes.map((n) => [n, true]));
  assert.equal(s.frames_used, cli('pca', MOUSE).frames_used);
  assert.deepEqual(pageErrors, []);
});
