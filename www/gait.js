// The gait and its prediction: the handles on the height panel (gait-handles.js), the
// amplitude/offset controls and the gait modes (circle, ellipse, drawn, observed). Every move
// integrates the ready field (Analysis.integrate, a fraction of a millisecond) and shows Δ;
// a release starts the gait's direct RFT in the pool, or a new analysis when the gait left
// the grid.
import { rftOf } from './analysis.js';
import { observedPath } from './observed.js';
import { gaitSpec } from './gait-handles.js';
import { reportError, clearError, warn, begin } from './status.js';
import { readGait, readNumber, readOptions, setGait } from './controls.js';
import { setNote as setTemplateNote } from './panels/template.js';
import { showPrediction } from './panels/performance.js';
import { percent } from './format.js';
import * as view from './view.js';
import { app, state, $, cancelled, warnFailures } from './app.js';
import { onModel, refresh, refreshPresetNote, redrawPerformance } from './update.js';

/** Largest |w| the gait reaches (the grid must cover it). */
export function extentOf(spec) {
  if (spec.kind === 'offset') return spec.amplitude;
  if (spec.kind === 'polyline') return Math.max(...spec.points.flat().map(Math.abs));
  return Math.max(Math.abs(spec.center[0]), Math.abs(spec.center[1])) + Math.max(Math.abs(spec.a), Math.abs(spec.b));
}

/** The controls' circle as a handles state. */
export function circleOfControls() {
  const { amplitude, offset } = readGait();
  return { mode: 'circle', center: [offset, 0], radius: amplitude - Math.abs(offset) };
}

/** amplitude/offset of the current gait for the read-outs ({} when it is not such a circle). */
export function circleOf(spec) {
  return spec.kind === 'offset' ? { amplitude: spec.amplitude, offset: spec.offset } : {};
}

/** Δ of the current gait from the ready field, into the table (runs on every move). */
export function showGeometric(entry, spec) {
  const { bracket } = readOptions();
  let shown;
  try {
    shown = entry.analysis.geometric(spec, bracket);
    clearError('gait');
  } catch (e) {
    reportError('gait', e);
    return false;
  }
  warn('masked', !(shown.masked > 0) ? ''
    : shown.geometric
      ? `${percent(shown.masked)} of the gait's area lies on grid nodes where the force balance failed: the geometric prediction (marked †) is from the rest of the gait`
      : `${percent(shown.masked)} of the gait's area lies on grid nodes where the force balance failed: the geometric prediction is withheld (direct RFT still runs); move the gait or change the model`);
  state.gaitMark = { amplitude: spec.kind === 'offset' ? spec.amplitude : null, geometric: shown.geometric };
  redrawPerformance();
  const known = entry.rft.get(JSON.stringify(spec));
  showPrediction({
    ...circleOf(spec), ...shown, rft: known?.rft ?? null, frame: entry.maps.frame, bracket, solver: entry.maps.solver,
  });
  $('height-canvas').dataset.gait = JSON.stringify(spec);
  return true;
}

/** Direct RFT of the current gait (after the geometric picture, cancellable). */
async function runGaitRft(entry, spec) {
  state.rftWork?.abort();
  const work = (state.rftWork = new AbortController());
  if (entry.rft.has(JSON.stringify(spec))) return;
  const end = begin('rft');
  try {
    await rftOf(app.pool, entry, spec, { signal: work.signal });
    end();
    if (state.entry === entry && JSON.stringify(app.handles.spec()) === JSON.stringify(spec)) {
      showGeometric(entry, spec);
      warnFailures('rft', entry.rft.get(JSON.stringify(spec)).solver);
    }
  } catch (e) {
    end(cancelled(e) ? undefined : e);
  }
}

/** A handle moved (the overlay is already redrawn): numbers from the ready field. The time
 *  from the event to the numbers is kept in <body data-ms-move> (bench-page.mjs). */
export function onHandleMove(gait) {
  const t0 = performance.now();
  const spec = gaitSpec(gait);
  if (gait.mode === 'circle' && spec.kind === 'offset') setGait(circleOf(spec));
  if (state.entry) showGeometric(state.entry, spec);
  if (state.entry && extentOf(spec) > state.entry.params.range) warn('gait', 'the gait leaves the grid: release to re-sample');
  document.body.dataset.msMove = (performance.now() - t0).toFixed(3);
}

export function onHandleCommit(gait) {
  const spec = gaitSpec(gait);
  if (!state.entry) return;
  if (extentOf(spec) > state.entry.params.range) {
    warn('gait', '');
    return onModel();
  }
  refreshPresetNote();
  runGaitRft(state.entry, spec);
}

/** The amplitude/offset inputs changed: the handles follow, then as a handle commit. */
export async function onGait() {
  let gait;
  try {
    gait = circleOfControls();
  } catch (e) {
    reportError('gait', e);
    return;
  }
  clearError('gait');
  $('gait-mode').value = 'circle';
  app.handles.setGait(gait);
  onHandleMove(gait);
  view.onModel();
  return refresh();
}

export function onGaitMode(mode) {
  if (mode === 'circle') return onGait();
  if (mode === 'draw') {
    app.handles.setGait({ mode: 'draw', points: [] });
    return;
  }
  const prev = app.handles.gait;
  let gait;
  if (mode === 'ellipse') {
    const [c, r] = prev.center ? [prev.center, prev.radius ?? Math.max(prev.a, prev.b)] : [[0, 0], 5];
    gait = { mode: 'ellipse', center: c, a: r, b: 0.6 * r, phi: 0 };
  } else {
    const path = observedPath(state.pca);
    if (!path) return reportError('gait', new Error('the data has no complete cycle for an observed path'));
    gait = { mode: 'observed', points: path.points };
  }
  app.handles.setGait(gait);
  onHandleMove(gait);
  onHandleCommit(gait);
}

/** "use this template": the data's waves n (when within the engine's range), amplitude and
 *  offset into the controls, said beside the button, then one model update. */
export function onTemplate({ waves, amplitude, offset }) {
  const set = [];
  const previous = $('waves').value;
  if (Number.isFinite(waves)) {
    $('waves').value = String(waves);
    try {
      readNumber('waves', 'waves n');
      set.push(`waves n = ${waves}`);
    } catch {
      $('waves').value = previous;
      try { readNumber('waves', 'waves n'); } catch { /* an invalid field keeps its own message beside it */ }
      set.push(`waves n kept at ${previous} (the fit's ${waves} is outside the engine's range)`);
    }
  }
  setGait({ amplitude, offset });
  set.push(`κmλs (amplitude) = ${amplitude}`, `offset x_c = ${offset}`);
  setTemplateNote(`set ${set.join(', ')}`);
  onGait();
}
