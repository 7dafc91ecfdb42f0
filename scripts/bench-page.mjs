#!/usr/bin/env node
// Page benchmarks of the live lab in headless Chromium (playwright-core), written into the
// results section of bench/PAGE.md (run `make build` first):
//
//   node scripts/bench-page.mjs            (ROUNDS=3 by default; ROUNDS=5 for steadier medians)
//
// - viscous model change → every geometric panel drawn: <body data-ms-geometric> (main.js:
//   from the change to the height map, prediction, sweeps drawn), fresh models (new drag
//   ratios, so no cache hit), median of ROUNDS;
// - granular-subsurface, 41 × 41 grid: the same, fresh waves each round;
// - one pointer move while dragging the centre: a synthetic pointermove dispatched on the
//   canvas, timed from dispatch to return (the overlay redraw and the numbers from the field
//   run synchronously in the handler), median and max of 60 moves;
// - bare sidewinding (21 × 21, 1.5 waves and more): ambiguous nodes, the flood in the pool;
// - the longest main-thread task (PerformanceObserver 'longtask') over all the updates above;
// - pool of 2 workers against 1 (`?workers=N`): granular-subsurface 41 × 41 model change.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { spawn } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const OUT = path.join(ROOT, 'bench', 'PAGE.md');
const ROUNDS = Number(process.env.ROUNDS ?? 3);
const TIMEOUT = 600_000;
const MARK = '<!-- results: written by scripts/bench-page.mjs -->';

function serve() {
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath, [path.join(ROOT, 'scripts', 'serve.mjs')], {
      env: { ...process.env, PORT: '0', HOST: '127.0.0.1' }, stdio: ['ignore', 'pipe', 'pipe'],
    });
    child.stdout.on('data', (d) => {
      const m = String(d).match(/http:\/\/127\.0\.0\.1:\d+\//);
      if (m) resolve({ child, url: m[0] });
    });
    child.on('exit', (code) => reject(new Error(`server exited with ${code}`)));
  });
}

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

async function open(browser, url) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 1000 } });
  await page.addInitScript(() => {
    window.longTasks = [];
    new PerformanceObserver((l) => l.getEntries().forEach((e) => window.longTasks.push(e.duration)))
      .observe({ type: 'longtask', buffered: true });
  });
  await page.goto(url);
  await settle(page);
  return page;
}

async function settle(page) {
  await page.waitForFunction(() => {
    const b = document.body.dataset;
    return Number(b.started) > 0 && b.done === b.started && b.state !== 'busy';
  }, null, { timeout: TIMEOUT, polling: 20 });
}

/** Change inputs (one 'change' event at the end) and return data-ms-geometric of the update
 *  (its data-ms-sampling, the part until the pool's last band arrived, stays on <body>). */
async function modelChange(page, values) {
  await page.evaluate(() => { delete document.body.dataset.msGeometric; delete document.body.dataset.msSampling; });
  await page.evaluate((vals) => {
    let last;
    for (const [id, v] of Object.entries(vals)) {
      last = document.getElementById(id);
      last.value = String(v);
      if (id === 'substrate') last.dispatchEvent(new Event('change', { bubbles: true }));
    }
    last.dispatchEvent(new Event('change', { bubbles: true }));
  }, values);
  await page.waitForFunction(() => document.body.dataset.msGeometric !== undefined, null, { timeout: TIMEOUT, polling: 10 });
  const ms = await page.evaluate(() => Number(document.body.dataset.msGeometric));
  await settle(page);
  return ms;
}

async function pointerMoves(page, n = 60) {
  return page.evaluate(async (count) => {
    const c = document.getElementById('height-canvas');
    const r = c.getBoundingClientRect();
    const [hx, hy] = JSON.parse(c.dataset.handles).centre;
    const ev = (type, dx) => new PointerEvent(type, { clientX: r.left + hx + dx, clientY: r.top + hy, pointerId: 1, bubbles: true });
    c.dispatchEvent(ev('pointerdown', 0));
    const times = [];
    for (let k = 1; k <= count; k++) {
      await new Promise(requestAnimationFrame); // one move per frame, as a pointer delivers them
      const t0 = performance.now();
      c.dispatchEvent(ev('pointermove', k % 20));
      times.push(performance.now() - t0);
    }
    c.dispatchEvent(ev('pointerup', 0));
    return times;
  }, n);
}

async function granular41(page, waves) {
  return modelChange(page, { substrate: 'granular-subsurface', grid: 41, waves });
}

async function main() {
  const { child, url } = await serve();
  const browser = await chromium.launch({ executablePath: process.env.CHROMIUM || '/usr/bin/chromium', args: ['--no-sandbox'] });
  try {
    const page = await open(browser, url);
    const workers = await page.evaluate(() => Number(document.body.dataset.workers));
    const longest = async () => page.evaluate(() => Math.max(0, ...window.longTasks.splice(0)));
    await longest(); // the first load (wasm compile, pca) is not an update
    const viscous = [];
    for (let k = 0; k < ROUNDS; k++) viscous.push(await modelChange(page, { 'drag-ratio': 1.6 + 0.1 * k }));
    const longViscous = await longest();
    const moves = await pointerMoves(page);
    await settle(page);
    const longMoves = await longest();
    const granular = [];
    for (let k = 0; k < ROUNDS; k++) granular.push(await granular41(page, 1 + 0.05 * (k + 1)));
    const longGranular = await longest();
    // Bare sidewinding on the default 21 × 21: tens of ambiguous nodes, whose flood of cold
    // solves (once ~0.5 s on the main thread) runs in the pool.
    // The substrate change (which rebuilds the law's controls) first and untimed; then fresh
    // waves each round, so that no round is a cache hit.
    await modelChange(page, { substrate: 'sidewinding', grid: 21 });
    const sidewinding = [];
    for (let k = 0; k < ROUNDS; k++) sidewinding.push(await modelChange(page, { waves: 1.5 + 0.05 * k }));
    const ambiguous = await page.evaluate(() => Number(document.body.dataset.ambiguous));
    const longSidewinding = await longest();
    await page.close();
    const pool = {};
    const sampling = {};
    for (const n of [1, 2]) {
      const p = await open(browser, `${url}?workers=${n}`);
      const [ts, ss] = [[], []];
      for (let k = 0; k < ROUNDS; k++) {
        ts.push(await granular41(p, 1.3 + 0.05 * k));
        ss.push(await p.evaluate(() => Number(document.body.dataset.msSampling)));
      }
      pool[n] = median(ts);
      sampling[n] = median(ss);
      await p.close();
    }
    const load = os.loadavg().map((v) => v.toFixed(1)).join(', ');
    const rows = [
      ['viscous model change → geometric panels drawn', '≤ 150 ms', `${median(viscous).toFixed(0)} ms (median of ${ROUNDS}: ${viscous.map((v) => v.toFixed(0)).join(', ')})`],
      ['granular-subsurface 41×41 model change → geometric panels', '≤ 1.5 s', `${(median(granular) / 1000).toFixed(2)} s (median of ${ROUNDS}: ${granular.map((v) => (v / 1000).toFixed(2)).join(', ')})`],
      ['one pointer move while dragging → numbers and redraw', '≤ 16 ms', `${median(moves).toFixed(2)} ms median, ${Math.max(...moves).toFixed(2)} ms max of ${moves.length}`],
      ['bare sidewinding 21×21 model change (ambiguity flood in the pool) → geometric panels', '–', `${(median(sidewinding) / 1000).toFixed(2)} s (median of ${ROUNDS}; ${ambiguous} ambiguous nodes in the last)`],
      ['longest main-thread task during these updates (viscous / dragging / granular / sidewinding)', '≤ 50 ms',
        `${longViscous.toFixed(0)} / ${longMoves.toFixed(0)} / ${longGranular.toFixed(0)} / ${longSidewinding.toFixed(0)} ms`],
      ['pool of 2 workers vs 1 (granular 41×41), whole update', '≥ 1.7×', `${(pool[1] / pool[2]).toFixed(2)}× (${(pool[1] / 1000).toFixed(2)} s → ${(pool[2] / 1000).toFixed(2)} s)`],
      ['pool of 2 workers vs 1 (granular 41×41), sampling only', '≥ 1.7×', `${(sampling[1] / sampling[2]).toFixed(2)}× (${(sampling[1] / 1000).toFixed(2)} s → ${(sampling[2] / 1000).toFixed(2)} s)`],
    ];
    const table = [
      MARK,
      '',
      `Measured ${new Date().toISOString().slice(0, 16)} UTC, ${os.cpus().length} cores, load average ${load} (shared machine), page pool ${workers} workers, ROUNDS=${ROUNDS}.`,
      '',
      '| action | target | measured |',
      '|---|---|---|',
      ...rows.map((r) => `| ${r.join(' | ')} |`),
      '',
    ].join('\n');
    const doc = fs.existsSync(OUT) ? fs.readFileSync(OUT, 'utf8') : '';
    const head = doc.includes(MARK) ? doc.slice(0, doc.indexOf(MARK)) : doc;
    fs.mkdirSync(path.dirname(OUT), { recursive: true });
    fs.writeFileSync(OUT, head + table);
    process.stdout.write(table);
  } finally {
    await browser.close();
    child.kill();
  }
}

main().catch((e) => {
  console.error(e);
  process.exitCode = 1;
});
