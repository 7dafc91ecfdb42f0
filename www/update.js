// One analysis per model and everything it shows: a model change samples the connection
// grid once over the pool (analysis.js, cached by its parameters), then the height maps, the
// gait's prediction, the amplitude (or sidewinding) and turning sweeps, and direct RFT of the
// gait and of every swept amplitude as they arrive. A newer change cancels older work.
import { sweepParams, sweeps, rftOf, breathe } from './analysis.js';
import { withinBudget } from './budget.js';
import { begin, reportError, clearError, progress, timing, warn } from './status.js';
import { readModel, readGait, readGrid, readComponent, readOptions, applyPreset, presetChanges } from './controls.js';
import { showHeightNumbers, drawHeight, updateComponentChoices } from './panels/height.js';
import { showSweepNumbers, showTurning, drawPerformance, showAnimal, animalOf } from './panels/performance.js';
import * as view from './view.js';
import * as band from './panels/band.js';
import { app, state, $, cancelled, draw, warnFailures } from './app.js';
import { extentOf, circleOf, circleOfControls, showGeometric, onHandleCommit } from './gait.js';

/** The analysis on screen if it is the one of the current controls (else null: stale). */
export function currentAnalysis() {
  try {
    const sweep = sweepParams(readModel(), readGrid(), extentOf(app.handles.spec()), readOptions().bracket);
    return state.entry && app.analyses.describe(sweep).key === state.entry.key ? state.entry : null;
  } catch {
    return null;
  }
}

function sweepOf() {
  return withinBudget(app.gp, 'curve', sweepParams(readModel(), readGrid(), extentOf(app.handles.spec()), readOptions().bracket));
}

export function redrawHeight() {
  const entry = state.entry;
  if (!entry) return;
  const plot = draw('height plot', () => drawHeight(app.gp, entry.maps, readComponent()));
  if (plot) app.handles.setPlot(plot);
}

/** Redraw the performance plot at the next animation frame: RFT points arriving together
 *  cost one draw (a plot is ~20 ms of main-thread work). */
export function redrawPerformance() {
  if (state.performanceFrame) return;
  state.performanceFrame = requestAnimationFrame(() => {
    state.performanceFrame = 0;
    const s = state.shownSweep;
    if (s) draw('performance plot', () => drawPerformance(app.gp, s, animalOf(state.preset), gaitMarkOf(s)));
  });
}

/** The current gait as plot_performance marks it, in the sweep's measure (Δx or Δ). */
function gaitMarkOf(sweep) {
  const g = state.gaitMark;
  return g && { amplitude: g.amplitude, value: g.geometric ? g.geometric[sweep.measure] : null };
}

/** Geometric sweep + the RFT points known so far, as the performance panel reads it. */
function sweepView(entry, sw) {
  const points = sw.curve.points.map((p) => ({
    amplitude: p.x, offset: 0, geometric: p.geometric, masked: p.masked,
    rft: entry.rft.get(JSON.stringify({ kind: 'offset', amplitude: p.x, offset: 0 }))?.rft ?? null,
  }));
  return { points, optimum: sw.curve.optimum, solver: entry.maps.solver, measure: sw.kind === 'sidewinding' ? 'bl' : 'dx' };
}

/** The ambiguity search's count (bindings `ambiguous_nodes`), in <body data-ambiguous> too. */
function warnAmbiguous(n) {
  document.body.dataset.ambiguous = String(n);
  warn('ambiguous', n > 0
    ? `${n} grid nodes are ambiguous: from the viscous start the force balance converges to another solution there; the field follows the branch continued from the centre line`
    : '');
}

/** Show everything geometric of `entry`, in short main-thread tasks. */
async function showAnalysis(entry, sweep) {
  state.entry = entry;
  view.onHeight(entry.maps);
  document.body.dataset.analysis = entry.key;
  const maps = entry.maps;
  showHeightNumbers(maps, entry.params.range);
  warnFailures('analysis', maps.solver);
  warnAmbiguous(maps.ambiguous_nodes?.length ?? 0);
  warn('height plot', updateComponentChoices(maps) ? 'β components need frame mpc: showing x' : '');
  redrawHeight();
  await breathe();
  showGeometric(entry, app.handles.spec());
  await breathe();
  const sw = await sweeps(entry, sweep, readGait().amplitude);
  await breathe();
  state.shownSweep = sweepView(entry, sw);
  showSweepNumbers(state.shownSweep);
  showTurning(sw.turning);
  band.onSweep(sweep);
  redrawPerformance();
  await new Promise(requestAnimationFrame); // runs after the redraw's own frame callback
}

/** Direct RFT of the gait and of every swept amplitude, filling in as they arrive. */
async function runSweepRft(entry, sweep, signal) {
  const end = begin('rft');
  try {
    const gait = app.handles.spec();
    const jobs = [rftOf(app.pool, entry, gait, { signal }).then(() => state.entry === entry && showGeometric(entry, app.handles.spec()))];
    const xs = entry.sweeps.get(JSON.stringify([sweep, readGait().amplitude]))?.curve.points.map((p) => p.x) ?? [];
    for (const x of xs) {
      const spec = { kind: 'offset', amplitude: x, offset: 0 };
      jobs.push(rftOf(app.pool, entry, spec, { signal }).then(() => {
        if (state.entry !== entry) return;
        state.shownSweep = sweepView(entry, entry.sweeps.get(JSON.stringify([sweep, readGait().amplitude])));
        showSweepNumbers(state.shownSweep);
        redrawPerformance();
      }));
    }
    await Promise.all(jobs);
    const solver = { solves: 0, failures: 0 };
    for (const r of entry.rft.values()) { solver.solves += r.solver.solves; solver.failures += r.solver.failures; }
    warnFailures('rft', solver);
    end();
  } catch (e) {
    end(cancelled(e) ? undefined : e);
  }
}

/** A model (or sweep) change: one analysis (cached by its parameters), then RFT. */
/** The head frame turns with the head's own swing, so the connection there is large and
 *  the first-order height-function prediction misses most of the motion (the paper uses the
 *  mean and minimum-perturbation frames): say so beside the numbers. */
function warnFrame() {
  warn('frame', $('frame').value === 'head'
    ? 'head frame: this frame swings with the head, so the connection is large and the geometric (height-function) prediction can be far from direct RFT; the paper uses the mean or mpc frame'
    : '');
}

export async function onModel() {
  warnFrame();
  refreshPresetNote();
  view.onModel();
  state.work?.abort();
  state.rftWork?.abort();
  const work = (state.work = new AbortController());
  const t0 = performance.now();
  const end = begin('analysis');
  let sweep;
  let entry;
  try {
    sweep = sweepOf();
    const described = app.analyses.describe(sweep);
    entry = app.analyses.cached(described.key);
    if (!entry) {
      entry = await app.analyses.build(described, {
        signal: work.signal,
        onProgress: (done, total) => work === state.work && progress(done, total),
        onSampled: () => timing('sampling', performance.now() - t0),
        onChecking: () => work === state.work && progress(0, 0),
      });
    }
    if (work.signal.aborted) throw Object.assign(new Error('cancelled'), { cancelled: true });
    await showAnalysis(entry, sweep);
    progress(1, 1);
    timing('geometric', performance.now() - t0);
    end();
  } catch (e) {
    if (work === state.work) progress(1, 1);
    end(cancelled(e) ? undefined : e);
    return;
  }
  await runSweepRft(entry, sweep, work.signal);
  if (work === state.work) timing('update', performance.now() - t0);
}

export function refreshPresetNote() {
  try {
    showAnimal(state.preset, state.preset ? presetChanges(state.preset) : []);
  } catch (e) {
    reportError('preset', e);
  }
}

/** The gait or an option changed on the same model: everything geometric again from the
 *  ready field (the sweeps follow the amplitude and the bracket), then the gait's RFT. */
export async function refresh() {
  let sweep;
  try {
    sweep = sweepOf();
  } catch {
    return onModel(); // which reports the refusal as the analysis' own error
  }
  if (!state.entry || app.analyses.describe(sweep).key !== state.entry.key) return onModel();
  // The analysis on screen is the current model's: an earlier refusal of the inputs is over.
  clearError('analysis');
  const end = begin('gait');
  try {
    await showAnalysis(state.entry, sweep);
    onHandleCommit(app.handles.gait); // starts the RFT job before this one ends: no idle moment
    end();
  } catch (e) {
    end(e);
  }
}

export function onPreset(name) {
  clearError('preset');
  if (!name) {
    state.preset = null;
    refreshPresetNote();
    redrawPerformance();
    return;
  }
  const preset = state.presets.find((p) => p.name === name);
  try {
    if (!preset) throw new Error(`unknown preset ${name}`);
    applyPreset(preset);
  } catch (e) {
    reportError('preset', e);
    return;
  }
  state.preset = preset;
  clearError('gait');
  $('gait-mode').value = 'circle';
  app.handles.setGait(circleOfControls());
  onModel();
}

/** The results on screen, for the exports of issue 13 (view.js). */
export function shownResults() {
  const e = state.entry;
  const spec = app.handles.spec();
  const prediction = e && {
    ...circleOf(spec), ...e.analysis.geometric(spec, readOptions().bracket),
    rft: e.rft.get(JSON.stringify(spec))?.rft ?? null, frame: e.maps.frame, solver: e.maps.solver,
  };
  return { pca: state.pca, height: e?.maps, heightRange: e?.params.range, sweep: state.shownSweep, prediction };
}
