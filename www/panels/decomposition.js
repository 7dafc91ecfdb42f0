// Error decomposition beside the prediction table (bindings/science.rs `decompose`): the five
// estimates of the net displacement per cycle as horizontal bars (bl, BL/cycle) and the one
// sentence of the error budget saying which error dominates. On demand (one click), because it
// samples the connection again and runs direct RFT twice.
//
// `run(method, payload)` (main.js: the compute worker's call, budgeted) is the one place that
// talks to the workers.
import { $ } from '../dom.js';

const ENTRIES = [
  ['linear_curl', '∬ dA'],
  ['linear_total', '∬ DA'],
  ['exp_map', 'exp map'],
  ['body_velocity_integral', '∮ ξ dt (true ξ)'],
  ['rft', 'direct RFT'],
];


function draw(result) {
  const box = $('decomposition-bars');
  const d = result.decomposition;
  const max = Math.max(...ENTRIES.map(([k]) => d[k].bl), 1e-12);
  box.replaceChildren(...ENTRIES.map(([key, label]) => {
    const row = document.createElement('div');
    row.className = 'decomposition-row';
    row.setAttribute('data-testid', `decomposition-${key}`);
    const name = document.createElement('span');
    name.textContent = label;
    const bar = document.createElement('span');
    bar.className = 'decomposition-bar';
    bar.style.width = `${(100 * d[key].bl) / max}%`;
    const value = document.createElement('span');
    value.textContent = d[key].bl.toFixed(3);
    row.append(name, bar, value);
    return row;
  }));
  $('decomposition-summary').textContent = result.error_budget.summary;
}

/** Wires the decomposition button; `params()` returns the current predict parameters. */
export function initDecomposition({ run, params, onError }) {
  const button = $('decomposition-run');
  if (!button) return;
  button.addEventListener('click', async () => {
    button.disabled = true;
    $('decomposition-summary').textContent = 'computing…';
    try {
      draw(await run('decompose', params()));
      button.dataset.state = 'done';
    } catch (e) {
      // Declined beyond the work budget: say so here too (budget.js).
      $('decomposition-summary').textContent = e.declined ? e.message : '';
      button.dataset.state = e.declined ? 'declined' : 'error';
      onError(e);
    } finally {
      button.disabled = false;
    }
  });
}
