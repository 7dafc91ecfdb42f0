// Uncertainty band of the performance curve: the curve's min–max over one varied
// input (bindings `curve_band`, crate/src/analysis/bands.rs; the numbers of the CLI's
// `curve --vary NAME=lo:hi[:k]`), shaded behind the geometric curve (grey) and the direct-RFT
// markers (red). The choices are the paper's ranges that the presets carry (Tables S1/S2:
// n ± sd, μ ± sd; Fig. 6E: the worm's drag ratio 1.5–2.5): the chosen preset's, or without a
// preset those of every preset on the same substrate; lo, hi and the sample count can be edited.
// The band runs in the compute worker (worker.js), newest wins. `#band-status` carries
// data-state (none | computing | done | declined | error; declined: beyond the work budget,
// budget.js), data-vary (the spec) and data-band: JSON
// [[x, geometric min, max, rft min, max]] of the plotted measure (dx, or bl for sidewinding);
// null where a run's gait reads masked nodes (the geometric band is withheld and broken there).
// createBand(ctx) is called once by main.js; ctx: run(method, payload) (the worker call,
// budgeted), presets(), preset() (the chosen one), onBand() (redraw the performance plot),
// begin (status.js: marks the band's run).
import { $ } from '../dom.js';

// The curve's own abscissa: varying it moves nothing along an amplitude curve.
const ABSCISSA = 'amplitude';
const SHADES = [['geometric', 0, 'geometric band'], ['rft', 1, 'direct RFT band']];

const trim = (v) => String(Number(v.toPrecision(12)));

export function createBand(ctx) {
  let listed = []; // the choices in the select, [{name, lo, hi, label}]
  let lastSweep = null;
  let shown = null; // {key, vary, measure, points}
  let gen = 0;
  let restoring = null; // a saved choice, applied once the choices are listed

  /** The paper's ranges for `model` (the sweep's model keys), as select choices. */
  function choicesFor(model) {
    const preset = ctx.preset();
    const from = preset ? [preset] : ctx.presets().filter((p) => p.params.substrate === model.substrate);
    const out = [];
    for (const p of from) {
      for (const r of p.ranges ?? []) {
        if (r.name === ABSCISSA || !(r.name in model)) continue;
        const label = `${r.name} ${trim(r.lo)}–${trim(r.hi)} (${p.name})`;
        if (!out.some((c) => c.label === label)) out.push({ name: r.name, lo: r.lo, hi: r.hi, label, source: r.source });
      }
    }
    return out;
  }

  function list(model) {
    const next = choicesFor(model);
    if (JSON.stringify(next) === JSON.stringify(listed)) return;
    const select = $('band-vary');
    const before = picked()?.label;
    listed = next;
    const option = (c, i) => Object.assign(new Option(c.label, String(i)), { title: c.source });
    select.replaceChildren(new Option('none', ''), ...listed.map(option));
    // The same range stays chosen (with the numbers as edited); another range is not implied.
    const keep = listed.findIndex((c) => c.label === before);
    select.value = keep >= 0 ? String(keep) : '';
    if (restoring) apply(restoring);
  }

  function apply(saved) {
    const i = listed.findIndex((c) => c.name === saved.name);
    if (i < 0) return;
    restoring = null;
    $('band-vary').value = String(i);
    $('band-lo').value = saved.lo;
    $('band-hi').value = saved.hi;
    $('band-k').value = saved.k ?? '';
  }

  /** The chosen entry of `listed`, or null ('none'). */
  const picked = () => ($('band-vary').value === '' ? null : listed[Number($('band-vary').value)] ?? null);

  /** The chosen variation `{name, lo, hi, k}` (inputs as typed), or null. */
  function choice() {
    const c = picked();
    if (!c) return null;
    return { name: c.name, lo: $('band-lo').value, hi: $('band-hi').value, k: $('band-k').value };
  }

  /** Puts a saved choice (view state) into the controls, now or once its choice is listed. */
  function restore(saved) {
    restoring = saved ?? null;
    if (restoring) apply(restoring);
  }

  function spec(c) {
    return `${c.name}=${c.lo}:${c.hi}${c.k === '' ? '' : `:${c.k}`}`;
  }

  function status(state, text, extra = {}) {
    const el = $('band-status');
    el.textContent = text;
    el.dataset.state = state;
    el.dataset.vary = extra.vary ?? '';
    el.dataset.band = extra.band ?? '';
  }

  /** The band's numbers as data-band lists them. */
  function rows(b) {
    return b.points.map((p) => [p.x, p.band.geometric[b.measure].min, p.band.geometric[b.measure].max,
      p.band.rft?.[b.measure].min ?? null, p.band.rft?.[b.measure].max ?? null]);
  }

  async function run() {
    const c = choice();
    const g = ++gen;
    if (!c || !lastSweep) {
      if (shown) ctx.onBand();
      shown = null;
      status('none', '');
      return;
    }
    const vary = spec(c);
    const params = { ...lastSweep, rft: true };
    const key = JSON.stringify([params, vary]);
    if (shown?.key === key) return;
    if (shown) ctx.onBand();
    shown = null;
    status('computing', `band over ${vary}: computing…`, { vary });
    const end = ctx.begin('band');
    try {
      const r = await ctx.run('curve_band', { params, vary: [vary] });
      if (g !== gen) return end();
      shown = { key, vary, measure: lastSweep.kind === 'sidewinding' ? 'bl' : 'dx', points: r.points };
      const runs = r.points[0]?.band.values.length ?? 0;
      const withheld = r.points.filter((p) => Number.isNaN(p.band.geometric[shown.measure].min)).length;
      status('done', `band over ${vary}: min–max of ${runs} runs`
        + (withheld ? `; geometric band withheld at ${withheld} amplitudes (a run reads masked nodes)` : ''),
      { vary, band: JSON.stringify(rows(shown)) });
      ctx.onBand();
      end();
    } catch (e) {
      if (g !== gen) return end();
      if (e.declined) status('declined', `band over ${vary}: ${e.message}`, { vary });
      else status('error', `band over ${vary}: failed`, { vary });
      end(e);
    }
  }

  /** The shown band as plot_performance's `bands` ([{label, x, lo, hi, color}]), or undefined. */
  function shades() {
    if (!shown) return undefined;
    const m = shown.measure;
    const x = shown.points.map((p) => p.x);
    const out = [];
    for (const [estimate, color, label] of SHADES) {
      if (!shown.points.every((p) => p.band[estimate])) continue;
      out.push({
        label: `${label} (${shown.vary})`, x, color,
        lo: shown.points.map((p) => p.band[estimate][m].min), hi: shown.points.map((p) => p.band[estimate][m].max),
      });
    }
    return out;
  }

  /** After each sweep shown: `sweep` is its curve parameters (analysis.js sweepParams). */
  function onSweep(sweep) {
    lastSweep = sweep;
    const { kind, from, to, points, grid, bracket, rft, ...model } = sweep;
    list(model);
    run();
  }

  $('band-vary').addEventListener('change', () => {
    const c = picked();
    $('band-lo').value = c ? trim(c.lo) : '';
    $('band-hi').value = c ? trim(c.hi) : '';
    $('band-k').value = '';
    run();
  });
  for (const id of ['band-lo', 'band-hi', 'band-k']) $(id).addEventListener('change', run);
  return { choice, restore, shades, onSweep };
}
