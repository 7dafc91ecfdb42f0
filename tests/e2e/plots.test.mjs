// End-to-end test of two plot options in headless Chromium (playwright-core): the connection
// as a quiver over the height function and the uncertainty band behind the
// performance curve, drawn into their canvases, kept in the URL hash over a reload,
// and the band's numbers equal to the CLI's `curve --vary` for the same model.
// Needs `make build`. Run: node --test tests/e2e/plots.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { changedFrom, launchChromium, pixels, settled, startServer } from './browser.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const SETTLE_MS = 180_000;
// Band fills over white at plotters' 20 % opacity: grey (geometric), red (RFT, tab10 red
// 214, 39, 40), and the red over the grey where both estimates overlap.
const BAND_COLOURS = [[204, 204, 204], [247, 212, 212], [206, 171, 171]];

let server;
let browser;
let page;
let url;
const pageErrors = [];

async function settle() {
  const s = await settled(page, SETTLE_MS);
  assert.equal(s.state, 'idle', `page shows errors: ${s.errors}`);
}

before(async () => {
  ({ child: server, url } = await startServer(ROOT));
  browser = await launchChromium();
  const context = await browser.newContext({ viewport: { width: 1440, height: 1000 }, deviceScaleFactor: 1 });
  page = await context.newPage();
  page.on('pageerror', (e) => pageErrors.push(String(e)));
  await page.goto(url);
  await settle();
});

after(async () => {
  await browser?.close();
  server?.kill();
});

/** Near-black pixels of the height canvas (arrows are 75 % black; the isolines lighter). */
const darkPixels = () => page.$eval('#height-canvas', (c) => {
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let n = 0;
  for (let i = 0; i < d.length; i += 4) if (d[i] < 90 && d[i + 1] < 90 && d[i + 2] < 90) n++;
  return n;
});

const savedView = () => page.evaluate(() => JSON.parse(decodeURIComponent(location.hash.replace(/^#view=/, ''))));

test('the height panel overlays the connection row as arrows, and the choice is in the URL', async () => {
  const before = await pixels(page, 'height-canvas');
  const dark = await darkPixels();
  await page.check('#height-quiver');
  await changedFrom(page, 'height-canvas', before.hash, SETTLE_MS);
  // A 41-node grid at stride 3 gives 14 × 14 arrows of several dark pixels each.
  assert.ok(await darkPixels() > dark + 500, `arrows add dark pixels: ${dark} → ${await darkPixels()}`);
  await page.waitForFunction(() => decodeURIComponent(location.hash).includes('"heightQuiver":true'), null, { timeout: SETTLE_MS });
  assert.equal((await savedView()).panels.heightQuiver, true);
  // Another component shows its own row of the connection: a different picture.
  const withX = await pixels(page, 'height-canvas');
  await page.selectOption('#component', 'theta');
  await changedFrom(page, 'height-canvas', withX.hash, SETTLE_MS);
  await page.selectOption('#component', 'x');
});

/** The fraction of pixels in the band's colours on the column halfway between curve points
 *  k and k+1, over the inner 80 % of the band's height there. */
function bandColumnFill(k, rows) {
  return page.$eval('#performance-canvas', (c, { k, rows, colours }) => {
    const a = JSON.parse(c.dataset.area);
    const s = c.width / c.getBoundingClientRect().width;
    const px = (x) => s * (a.left + ((x - a.x[0]) / (a.x[1] - a.x[0])) * a.width);
    const py = (y) => s * (a.top + ((a.y[1] - y) / (a.y[1] - a.y[0])) * a.height);
    const mid = (i) => (rows[k][i] + rows[k + 1][i]) / 2;
    const x = Math.round(px((rows[k][0] + rows[k + 1][0]) / 2));
    const [top, bottom] = [py(Math.max(mid(2), mid(4))), py(Math.min(mid(1), mid(3)))];
    const y0 = Math.round(top + 0.1 * (bottom - top));
    const y1 = Math.round(bottom - 0.1 * (bottom - top));
    const d = c.getContext('2d').getImageData(x, y0, 1, y1 - y0 + 1).data;
    let hit = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (colours.some((col) => col.every((v, j) => Math.abs(d[i + j] - v) <= 4))) hit++;
    }
    return { hit, total: d.length / 4 };
  }, { k, rows, colours: BAND_COLOURS });
}

/** The model on the controls as CLI flags (as the page-vs-CLI sweep test reads them). */
const modelFlags = () => page.evaluate(() => {
  const v = (id) => document.getElementById(id).value;
  const flags = ['--substrate', v('substrate'), '--waves', v('waves'), '--frame', v('frame'), '--grid', v('grid')];
  for (const el of document.querySelectorAll('#substrate-params [data-testid]')) flags.push(`--${el.id}`, el.value);
  if (document.getElementById('bracket').checked) flags.push('--bracket');
  return flags;
});

test('a drag-ratio band is shaded behind the performance curve with the CLI curve --vary numbers', async () => {
  // The default model is viscous: its choices are the ranges of the viscous preset (c-elegans),
  // the drag ratio 1.5–2.5 of Fig. 6E among them.
  const option = await page.$$eval('#band-vary option', (os) => os.find((o) => o.textContent.startsWith('drag_ratio 1.5–2.5'))?.value);
  assert.ok(option, 'the drag-ratio range is offered');
  await page.selectOption('#band-vary', option);
  await page.waitForFunction(() => document.getElementById('band-status').dataset.state === 'done'
    && document.getElementById('performance-canvas').dataset.bands === '2', null, { timeout: SETTLE_MS, polling: 100 });
  await settle();
  const status = await page.$eval('#band-status', (el) => ({ ...el.dataset }));
  assert.equal(status.vary, 'drag_ratio=1.5:2.5');
  const rows = JSON.parse(status.band);

  // Drawn: the column between the last two curve points (right, away from the upper-left
  // legend's translucent box) is mostly band colour.
  const k = rows.length - 2;
  const fill = await bandColumnFill(k, rows);
  assert.ok(fill.total >= 10 && fill.hit > 0.6 * fill.total, `band pixels between points ${k} and ${k + 1}: ${fill.hit} of ${fill.total}`);

  // The same numbers as the CLI: the page's curve is `curve --kind amplitude --from 1 --to T
  // --samples T` on the model (analysis.js), here with --rft and the same --vary.
  const xs = rows.map((r) => r[0]);
  const run = spawnSync(process.execPath, [path.join(ROOT, 'cli', 'geophase.mjs'), 'curve', ...await modelFlags(),
    '--kind', 'amplitude', '--from', String(xs[0]), '--to', String(xs.at(-1)), '--samples', String(xs.length),
    '--rft', '--vary', status.vary], { encoding: 'utf8' });
  assert.equal(run.status, 0, run.stderr);
  const cli = JSON.parse(run.stdout).band.points.map((p) => [p.x, p.band.geometric.dx.min, p.band.geometric.dx.max, p.band.rft.dx.min, p.band.rft.dx.max]);
  assert.deepEqual(rows, cli, 'same abscissae and band ends, bit for bit (one wasm, one set of runs)');

  // The choice is in the URL, and a reload brings back the band and the arrows.
  await page.waitForFunction(() => location.hash.includes('drag_ratio'), null, { timeout: SETTLE_MS });
  assert.deepEqual((await savedView()).panels.band, { name: 'drag_ratio', lo: '1.5', hi: '2.5', k: '' });
  await page.reload();
  await page.waitForFunction(() => document.getElementById('band-status').dataset.state === 'done', null, { timeout: SETTLE_MS, polling: 100 });
  await settle();
  assert.equal(await page.isChecked('#height-quiver'), true);
  assert.equal(await page.$eval('#band-status', (el) => el.dataset.band), status.band);

  // None: the band goes, and the same column is no longer band-coloured.
  await page.selectOption('#band-vary', '');
  await page.waitForFunction(() => document.getElementById('performance-canvas').dataset.bands === '0', null, { timeout: SETTLE_MS, polling: 100 });
  const bare = await bandColumnFill(k, rows);
  assert.ok(bare.hit < 0.2 * bare.total, `no band: ${bare.hit} of ${bare.total}`);
});

test('no page errors', () => {
  assert.deepEqual(pageErrors, []);
});
