// An HDF5 file dropped on the page (the drop zone's drop event with the file's bytes as a
// File): the page reads it in the wasm, says what it read (format, unit, frame rate), and
// shows its eigenmodes, the same numbers as the CLI prints for that file. Serves www/ with
// scripts/serve.mjs like page.test.mjs. Needs `make build` and ../shared/data.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { openPage, settled, startBrowser } from './browser.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const FILE = path.join(ROOT, '..', 'shared', 'data', 'hdf5_examples', 'wormpose_features.h5');
const skip = fs.existsSync(FILE) ? false : `shared data not found at ${FILE}`;
let session;
let page;
const pageErrors = [];

const settle = (min) => settled(page, 180_000, min);
const text = (id) => page.$eval(`#${id}`, (el) => el.textContent);

before(async () => {
  if (skip) return;
  session = await startBrowser(ROOT);
  ({ page } = await openPage(session, { errors: pageErrors }));
  await settle(1);
});

after(() => session?.close());

test('a WormPose .h5 dropped on the page gives the eigenmodes the CLI gives', { skip }, async () => {
  const cli = spawnSync(process.execPath, [path.join(ROOT, 'cli', 'geophase.mjs'), 'pca', FILE], { encoding: 'utf8' });
  assert.equal(cli.status, 0, cli.stderr);
  const want = JSON.parse(cli.stdout);
  const bytes = [...fs.readFileSync(FILE)];
  await page.evaluate((b) => {
    const dt = new DataTransfer();
    dt.items.add(new File([new Uint8Array(b)], 'wormpose_features.h5'));
    document.getElementById('drop-zone').dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, bytes);
  await page.waitForFunction(() => document.getElementById('data-source').textContent.includes('wormpose_features.h5'), null, { timeout: 120_000 });
  await page.waitForFunction((n) => document.getElementById('frames-total').textContent.replace(/\D/g, '') === String(n), want.frames_total, { timeout: 120_000 });
  await settle(2);
  assert.equal(await text('errors'), '', 'no error shown');
  assert.match(await text('read-as'), /wormpose_features\.h5: WormPose HDF5, px, 15 Hz/);
  for (let i = 1; i <= 2; i++) {
    const v = Number(await page.$eval(`#variance-${i}`, (el) => el.dataset.value));
    // The page and the CLI run the same wasm on the same bytes: the same double.
    assert.equal(v, want.variance_fraction[i - 1], `variance of mode ${i}`);
  }
  assert.deepEqual(pageErrors, []);
});
