#!/usr/bin/env node
// The page's side of scripts/bench-hdf5.sh: each FILE loaded through the page's file input in
// headless Chromium (playwright-core, a fresh page per file), timed from the input to the
// PCA on screen (<body data-*> job counters, as the e2e tests wait), with the peak resident
// memory of all Chromium processes above their level before the load (sampled every 50 ms
// from ps: the page, its workers and their wasm memories). Run `make build` first.
//
//   node scripts/bench-hdf5-page.mjs FILE...
import { execFileSync } from 'node:child_process';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchChromium, settled, startServer } from '../tests/e2e/browser.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const TIMEOUT = 900_000;

/** KiB resident in all processes named chromium (ps counts shared pages in each: an upper bound). */
function chromiumKiB() {
  try {
    return execFileSync('ps', ['-C', 'chromium', '-o', 'rss='], { encoding: 'utf8' })
      .split('\n').map(Number).filter(Number.isFinite).reduce((a, b) => a + b, 0);
  } catch {
    return 0;
  }
}

const { child: server, url } = await startServer(ROOT);
const browser = await launchChromium();
try {
  for (const file of process.argv.slice(2)) {
    const page = await browser.newPage({ viewport: { width: 1280, height: 1000 } });
    await page.goto(url);
    await settled(page, TIMEOUT);
    const base = chromiumKiB();
    let peak = base;
    const sampler = setInterval(() => { peak = Math.max(peak, chromiumKiB()); }, 50);
    const started = await page.evaluate(() => Number(document.body.dataset.started));
    const t0 = performance.now();
    await page.setInputFiles('#file-input', file);
    await page.waitForFunction(() => document.getElementById('data-source').textContent !== 'built-in example', null, { timeout: TIMEOUT });
    const out = await settled(page, TIMEOUT, started + 1);
    const seconds = (performance.now() - t0) / 1000;
    clearInterval(sampler);
    const frames = await page.$eval('#frames-used', (el) => el.dataset.value);
    console.log(`page ${path.basename(file)}: ${seconds.toFixed(1)} s to the PCA on screen (${out.state}), ${frames} frames used, Chromium +${Math.round((peak - base) / 1024)} MiB resident at peak (${Math.round(peak / 1024)} MiB in all)`);
    await page.close();
  }
} finally {
  await browser.close();
  server.kill();
}
