// Error decomposition beside the prediction table (bindings/science.rs `decompose`): the
// estimates of the net displacement per cycle as horizontal bars (bl, BL/cycle), each with its
// direction (degrees from the body axis) and its vector error against direct RFT averaged over
// the start phase (the decomposition's `reference`), and the one sentence of the error budget
// saying which error dominates. On demand (one click), because it samples the connection and
// the directional connection again and runs direct RFT.
//
// `run(method, payload)` (main.js: the compute worker's call, budgeted) is the one place that
// talks to the workers.
import { $ } from '../dom.js';
import { fmt, percent } from '../format.js';
import { helpButton } from '../help.js';

/** [key, label, what the estimate is]. */
const ENTRIES = [
  ['linear_curl', '∬ dA', 'the classic geometric prediction: the area integral of the curl height function of the linear connection A'],
  ['linear_total', '∬ DA', 'the same with the Lie bracket added, DA = dA + [A₁, A₂] (second order in the gait size)'],
  ['exp_map', 'exp map', 'the group exponential of the ∬ dA displacement, the SI\'s e^{ξ̄T}'],
  ['directional', '∮ ξ dt (directional)', 'the line integral of the body velocity along the gait, ξ read from the directional connection: every shape-velocity direction sampled, not only the linear fit; interpolated, no solves along the gait'],
  ['next_order', 'next order (Magnus)', 'the directional ξ composed on SE(2) to second order (Magnus expansion): the start of what non-commuting motions add'],
  ['body_velocity_integral', '∮ ξ dt (true ξ)', 'the same line integral with the body velocity solved at every phase of the gait (the force balance, no connection)'],
  ['rft', 'direct RFT', 'resistive force theory integrated over one cycle from the start phase t = 0'],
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
    const vector = document.createElement('span');
    vector.className = 'decomposition-vector';
    vector.dataset.direction = String(d[key].direction);
    vector.dataset.vectorError = String(d[key].vector_error);
    vector.textContent = `at ${fmt(d[key].direction, 3)}°, ${percent(d[key].vector_error)} off RFT`;
    vector.title = `direction atan2(dy, dx) from the body axis; vector error |Δ − Δ_ref| / |Δ_ref| against ${result.decomposition.reference} (direct RFT averaged over the start phase)`;
    const [help, note] = helpButton(ENTRIES.find(([k]) => k === key)[2], `decomposition-help-${key}`);
    row.append(name, bar, value, vector, help, note);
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
