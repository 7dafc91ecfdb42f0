// Species view: the grid of Fig. 5 for the paper's five systems (one preset per figure panel),
// one click. For each system: the x height function (sidewinders: y) with the animal's gait,
// and the performance curve (geometric, direct RFT, the animal's mean ± sd), drawn as SVG by the Rust figure functions (svg_map,
// svg_line) from `height` and `curve` results of the compute workers.
//
// `run(method, payload)` (main.js: the compute worker's call, budgeted) is the one place that
// talks to the workers.
import { $ } from '../dom.js';

/** Grid nodes per axis for the species view: coarse, so that the five systems take seconds. */
const GRID = 21;
const POINTS = 9;


/** One system per figure panel of the paper (Fig. 5A–D, 9C): the first preset of each. */
const onePerPanel = (list) => list.filter((p, i) => list.findIndex((q) => q.figure === p.figure) === i);

function card(preset) {
  const el = document.createElement('figure');
  el.className = 'species';
  el.setAttribute('data-testid', 'species-card');
  el.dataset.preset = preset.name;
  const caption = document.createElement('figcaption');
  caption.textContent = preset.description;
  el.append(caption);
  return el;
}

function svgNode(text, testid) {
  const box = document.createElement('div');
  box.setAttribute('data-testid', testid);
  box.className = 'species-plot';
  box.innerHTML = text; // SVG produced by our own wasm from numbers, not user markup
  return box;
}

async function drawOne(gp, run, preset, el) {
  const sidewinding = preset.params.substrate === 'sidewinding';
  const to = Math.max(10, Math.ceil(1.5 * preset.amplitude));
  const range = 1.2 * to;
  const [h, c] = await Promise.all([
    run('height', { preset: preset.name, range, grid: GRID }),
    run('curve', { preset: preset.name, kind: sidewinding ? 'sidewinding' : 'amplitude', from: 1, to, points: POINTS, grid: GRID, rft: true }),
  ]);
  const component = sidewinding ? 'y' : 'x';
  el.append(svgNode(gp.svg_map({
    title: `${preset.name}: dA_${component}`, m: h.m, lo: -range, hi: range, values: Array.from(h[component]),
    gaits: [{ amplitude: preset.amplitude }], width: 320, height: 260,
  }), 'species-height'));
  const pts = c.series[0].points;
  const measure = (d) => (sidewinding ? d.bl : d.dx);
  el.append(svgNode(gp.svg_line({
    title: `${preset.name}: ${sidewinding ? 'Δ' : 'Δx'} per cycle`, x_label: 'κmλs', y_label: 'BL/cycle', width: 320, height: 260,
    lines: [
      { label: 'geometric', x: pts.map((p) => p.x), y: pts.map((p) => measure(p.geometric)), color: 0 },
      { label: 'direct RFT', x: pts.map((p) => p.x), y: pts.map((p) => measure(p.rft)), dashed: true, color: 1 },
    ],
    crosses: [{ label: 'animal', x: preset.amplitude, y: preset.displacement, x_err: preset.amplitude_sd ?? 0, y_err: preset.displacement_sd }],
  }), 'species-curve'));
}

/** Wires the species button. `gp` is the initialised wasm module (main thread, for SVG only). */
export function initSpecies({ gp, run, presets, onError }) {
  const button = $('species-run');
  if (!button) return;
  button.disabled = false; // disabled in the markup until this handler exists
  button.addEventListener('click', async () => {
    const grid = $('species-grid');
    const status = $('species-status');
    button.disabled = true;
    grid.replaceChildren();
    status.textContent = 'computing…';
    status.dataset.state = 'busy';
    const list = onePerPanel(presets());
    try {
      await Promise.all(list.map((p) => {
        const el = card(p);
        grid.append(el);
        return drawOne(gp, run, p, el);
      }));
      status.textContent = `${list.length} systems`;
      status.dataset.state = 'done';
    } catch (e) {
      status.textContent = 'failed';
      status.dataset.state = 'error';
      onError(e);
    } finally {
      button.disabled = false;
    }
  });
}
