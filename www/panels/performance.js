// Performance panel: the prediction of the current gait (GM, directional and direct RFT, each
// with its direction and vector error against RFT) as text,
// the preset animal's measured displacement beside them, and the displacement-per-cycle curve
// of the amplitude sweep (with the animal's mean ± sd when a preset is chosen; direct-RFT
// markers appear as they arrive), the uncertainty band behind it when one is chosen
// (band.js), and the turning sweep as text.
import { fitCanvas } from '../canvas.js';
import { fmt, percent, solverText } from '../format.js';
import { $, setNumber, setText } from '../dom.js';

const canvas = () => $('performance-canvas');

const failures = (s) => s?.failures ?? 0;

/** The mark of a geometric value computed from the sound part of a gait that touches failed
 *  nodes (its masked share in the cell's title and the table's note). */
const PARTIAL = '†';

/** The prediction of the current gait: `amplitude`/`offset` (circles only), `geometric`
 *  (with `masked` the share of its area on failed nodes: a value from the sound part, or null
 *  when the engine withholds it), `rft` (null while the direct RFT check is computing),
 *  `directional` ({value, note}: the directional line integral, or null with a note while the
 *  field samples or when it cannot be read) and `estimates` ({gm, dir, rft}: bindings
 *  `compare` of each against direct RFT, or against itself while RFT computes). */
export function showPrediction(p) {
  for (const k of ['amplitude', 'offset']) {
    if (p[k] === undefined) {
      setText(`predict-${k}`, '–');
      $(`predict-${k}`).dataset.value = '';
    } else setNumber(`predict-${k}`, p[k]);
  }
  const masked = p.masked > 0;
  for (const [prefix, d] of [['gm', p.geometric], ['rft', p.rft]]) {
    for (const k of ['dx', 'dy', 'dtheta', 'bl']) {
      const id = `${prefix}-${k}`;
      const el = $(id);
      el.dataset.masked = prefix === 'gm' && masked ? String(p.masked) : '';
      if (!d) {
        const withheld = prefix === 'gm' && masked;
        setText(id, withheld ? `withheld (${percent(p.masked)} masked)` : 'computing…');
        el.title = withheld ? `${percent(p.masked)} of the gait's area lies on nodes where the force balance failed: too much for a value from the rest` : '';
        el.dataset.value = '';
        continue;
      }
      el.title = '';
      setNumber(id, d[k]);
      if (prefix === 'gm' && masked) {
        el.textContent += ` ${PARTIAL}`;
        el.title = `from the sound part of the gait: ${percent(p.masked)} of its area lies on nodes where the force balance failed`;
      }
    }
  }
  setText('predict-masked', masked
    ? (p.geometric
      ? `${PARTIAL} geometric value from the sound part: ${percent(p.masked)} of the gait's area lies on failed nodes`
      : `geometric value withheld: ${percent(p.masked)} of the gait's area lies on failed nodes`)
    : '');
  showDirectional(p.directional);
  showEstimates(p.estimates ?? {}, Boolean(p.rft));
  setText('gm-label', p.bracket ? 'geometric (DA)' : 'geometric');
  $('gm-label').title = p.bracket
    ? 'surface integral of the bracket-corrected height function DA = dA + [A₁, A₂]'
    : 'surface integral of the curl height function dA';
  setText('predict-frame', p.frame ?? '–');
  setText('predict-solver', solverText(p.solver));
  $('predict-solver').classList.toggle('warn', failures(p.solver) > 0);
}

/** The directional row: its value, or the note of why there is none yet. */
function showDirectional(dir) {
  const row = $('dir-row');
  row.dataset.state = dir?.value ? 'ready' : (dir?.state ?? 'none');
  for (const k of ['dx', 'dy', 'dtheta', 'bl']) {
    const id = `dir-${k}`;
    if (dir?.value) setNumber(id, dir.value[k]);
    else {
      setText(id, k === 'dx' ? (dir?.note ?? '–') : '');
      $(id).dataset.value = '';
    }
  }
}

/** Direction (degrees from the body axis) of each row, and its vector error against direct
 *  RFT once RFT is in. */
function showEstimates(estimates, rftKnown) {
  for (const prefix of ['gm', 'dir', 'rft']) {
    const e = estimates[prefix];
    const id = `${prefix}-direction`;
    if (e) setNumber(id, e.direction, 3);
    else {
      setText(id, '–');
      $(id).dataset.value = '';
    }
    if (prefix === 'rft') continue;
    const v = $(`${prefix}-vector`);
    const shown = e && rftKnown && Number.isFinite(e.vector_error);
    v.textContent = shown ? percent(e.vector_error) : '–';
    v.dataset.value = shown ? String(e.vector_error) : '';
  }
}

/** Sweep read-outs: amplitudes, solver counts, how it was computed and the optimum. */
export function showSweepNumbers(sweep) {
  const pending = sweep.points.filter((p) => !p.rft).length;
  const masked = sweep.points.filter((p) => p.masked > 0).length;
  setText('sweep-solver', `${sweep.points.length} amplitudes on the model's grid, ${solverText(sweep.solver)}`
    + (masked ? `; ${masked} on masked nodes (no geometric value)` : '')
    + (pending ? `; direct RFT computing… (${pending} to go)` : ''));
  // The full numbers, for scripts and tests that compare the page with the CLI's `sweep`.
  $('sweep-solver').dataset.points = JSON.stringify(sweep.points.map((q) => [q.amplitude, q.geometric?.dx ?? null, q.geometric?.dy ?? null, q.rft?.dx ?? null, q.rft?.dy ?? null]));
  $('sweep-solver').classList.toggle('warn', failures(sweep.solver) > 0);
  const o = sweep.optimum;
  const measure = sweep.measure === 'bl' ? 'Δ' : 'Δx';
  setText('sweep-optimum', o
    ? `; best ${measure}: geometric ${fmt(o.value, 3)} BL at κmλs ${fmt(o.x, 3)}`
      + (o.rft_x != null ? `, RFT ${fmt(o.rft_value, 3)} BL at ${fmt(o.rft_x, 3)}` : '')
    : '');
}

/** The turning sweep (Δθ per cycle against the offset x_c at the gait's amplitude). */
export function showTurning(turning) {
  const pts = turning.points;
  const last = pts[pts.length - 1];
  $('turning').dataset.points = JSON.stringify(pts.map((p) => [p.x, p.geometric.dtheta]));
  setText('turning', `turning: Δθ ${pts.map((p) => fmt(p.geometric.dtheta, 3)).join(', ')} rad/cycle`
    + ` at x_c = ${fmt(pts[0].x, 3)} … ${fmt(last.x, 3)}`);
}

/** The animal of a preset as plot_performance takes it, or undefined. */
export function animalOf(preset) {
  if (!preset) return undefined;
  return { amplitude: preset.amplitude, displacement: preset.displacement, displacement_sd: preset.displacement_sd };
}

/** The measured row of the table and the source line; hidden without a preset. */
export function showAnimal(preset, changes = []) {
  const row = $('animal-row');
  const source = $('preset-source');
  row.hidden = !preset;
  source.hidden = !preset;
  if (!preset) {
    $('animal-bl').dataset.value = '';
    return;
  }
  setText('animal-name', preset.name);
  setText('animal-amplitude', `at κmλs ${fmt(preset.amplitude, 3)}`);
  setText('animal-bl', `${fmt(preset.displacement, 3)} ± ${fmt(preset.displacement_sd, 3)}`);
  $('animal-bl').dataset.value = String(preset.displacement);
  $('animal-bl').dataset.sd = String(preset.displacement_sd);
  setText('preset-description', preset.description);
  setText('preset-citation', preset.source);
  setText('preset-modified', changes.length
    ? `Changed from the preset: ${changes.join(', ')} (the measured value is for the preset's values).`
    : '');
}

/** The curve as plot_performance reads it ({amplitude, geometric.dx, rft.dx}); with
 *  measure `bl` (sidewinding: mostly lateral motion) the plotted value is √(dx² + dy²). */
function plotted(sweep) {
  if (sweep.measure !== 'bl') return sweep.points;
  return sweep.points.map((p) => ({
    amplitude: p.amplitude, geometric: { dx: p.geometric.bl }, rft: p.rft && { dx: p.rft.bl },
  }));
}

/** The observed point in the curve's measure: Δx per cycle (the forward part) for the
 *  amplitude curve, Δ = √(Δx² + Δy²) for sidewinding; null without an observation. */
function observedPoint(sweep, observed) {
  if (!observed) return null;
  const s = sweep.measure === 'bl' ? observed.displacement : observed.forward;
  return { amplitude: observed.amplitude, displacement: s.mean, displacement_sd: s.sd };
}

/** The sweep's curve, the animal (a preset), `gait` = {amplitude | null, value}, the gait
 *  being edited (a triangle at its amplitude, a line for other gaits), the uncertainty
 *  `bands` (panels/band.js `shades`, or undefined) and what the loaded files showed
 *  (`observed` {amplitude, forward, displacement}, panels/observation.js, or null). */
export function drawPerformance(gp, sweep, animal, gait, bands, observed) {
  setText('performance-label', (sweep.measure === 'bl'
    ? 'Sidewinding: the curve shows Δ = √(Δx² + Δy²) per cycle.'
    : 'Δx per cycle against the gait amplitude, for centred circles (offset 0); the triangle marks the current gait, off the curve when its offset is not 0.')
    + (observed ? ` The purple dot is what the loaded files show: their ${sweep.measure === 'bl' ? 'displacement √(dx² + dy²)' : 'forward displacement dx'} per cycle, mean ± sd over cycles, at their measured κmλs.` : ''));
  const point = observedPoint(sweep, observed);
  fitCanvas(canvas());
  const area = gp.plot_performance(canvas(), plotted(sweep), animal, yLabel(sweep), bands, gait, point ?? undefined);
  canvas().dataset.gait = JSON.stringify(gait ?? null);
  canvas().dataset.observed = JSON.stringify(point ?? null);
  // Where the values landed, and how many bands are drawn (tests read both).
  canvas().dataset.area = JSON.stringify(area);
  canvas().dataset.bands = String(bands?.length ?? 0);
}

const yLabel = (sweep) => (sweep.measure === 'bl' ? 'Δ = √(Δx²+Δy²) (BL / cycle)' : undefined);

/** The SVG text of the performance plot as drawn (with the band), for the export. */
export function svgPerformance(gp, sweep, width, height, bands) {
  return gp.plot_performance({ width, height }, plotted(sweep), null, yLabel(sweep), bands, undefined);
}
