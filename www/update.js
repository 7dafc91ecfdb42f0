// One analysis per model and everything it shows: a model change samples the connection
// grid once over the pool (analysis.js, cached by its parameters), then the height maps, the
// gait's prediction, the amplitude (or sidewinding) and turning sweeps, and direct RFT of the
// gait and of every swept amplitude as they arrive, beside them the directional connection
// (sampled once per model over the pool) and from it the gait's directional prediction. A newer change cancels older work.
//
// createAnalysisView(deps) is called once by main.js; deps: gp (the bindings), pool,
// analyses, handles (gait-handles.js), state (app.js), work (protocol.js `newest`), views
// (view.js), band (panels/band.js), controls (controls.js), status (status.js), budget
// (budget.js).
import { sweepParams, sweeps, rftOf, breathe, directionalOf } from './analysis.js';
import { showHeightNumbers, drawHeight, updateComponentChoices, showFamilyNumbers } from './panels/height.js';
import { showSweepNumbers, showTurning, drawPerformance, showAnimal, animalOf, showPrediction } from './panels/performance.js';
import { circleOf, circleState } from './gait-handles.js';
import { percent } from './format.js';
import { isCancelled, throwIfAborted } from './protocol.js';
import { drawing } from './app.js';
import { $ } from './dom.js';

export function createAnalysisView({ gp, pool, analyses, handles, state, work, views, band, controls, status, budget }) {
  const { readModel, readGait, readGrid, readComponent, readOptions, applyPreset, presetChanges } = controls;
  const { begin, reportError, clearError, progress, timing, warn } = status;
  const { draw, warnFailures } = drawing(status);
  const extentOf = (spec) => gp.gait_extent(spec);
  const sweepOf = () => budget.withinBudget('curve', sweepParams(readModel(), readGrid(), extentOf(handles.spec()), readOptions().bracket));

  /** The analysis on screen if it is the one of the current controls (else null: stale). */
  function currentAnalysis() {
    try {
      const sweep = sweepParams(readModel(), readGrid(), extentOf(handles.spec()), readOptions().bracket);
      return state.entry && analyses.describe(sweep).key === state.entry.key ? state.entry : null;
    } catch {
      return null;
    }
  }

  /** The centre of the gait `spec`: a circle's or an ellipse's, a polyline's mean point. */
  function centreOf(spec) {
    if (spec.kind === 'offset') return [spec.offset, 0];
    if (spec.kind === 'ellipse') return spec.center;
    const n = spec.points.length;
    return [0, 1].map((c) => spec.points.reduce((a, p) => a + p[c], 0) / n);
  }

  /** The family about the gait's centre when `#height-family` asks for it and the entry can
   *  give it: `{centre}`, with `maps` (memoised per centre) when `withMaps`, or `{note}`
   *  saying why not. The numbers on every move need no maps (one height function less). */
  function familyOf(entry, spec, withMaps) {
    if (!$('height-family').checked) return null;
    if (entry.maps.frame === 'mpc') return { note: '(not defined in the mpc frame: choose mean or head)' };
    if (!entry.directionalField) return { note: '(waiting for the directional field)' };
    const centre = centreOf(spec);
    if (!withMaps) return { centre };
    const key = JSON.stringify(centre);
    if (entry.family?.key !== key) entry.family = { key, centre, maps: entry.directionalField.family_height(centre) };
    return entry.family;
  }

  /** The family height function's area integral over `spec` in the height panel. */
  function showFamily(entry, spec) {
    const family = familyOf(entry, spec, false);
    if (!family?.centre) return showFamilyNumbers(null, family?.note);
    try {
      const d = entry.directionalField.family_integrate(family.centre, spec);
      const exact = spec.kind === 'offset' || (spec.kind === 'ellipse' && spec.a === spec.b);
      showFamilyNumbers(d, exact ? '(a circle of the family: the directional line integral)' : '(not a circle: no prediction)');
    } catch (e) {
      showFamilyNumbers(null, `(${e.message})`);
    }
  }

  function redrawHeight() {
    const entry = state.entry;
    if (!entry) return;
    const spec = handles.spec();
    const family = familyOf(entry, spec, true);
    const plot = draw('height plot', () => drawHeight(gp, entry.maps, readComponent(), family?.maps ? family : null));
    if (plot) handles.setPlot(plot);
    showFamily(entry, spec);
  }

  /** The current gait as plot_performance marks it, in the sweep's measure (Δx or Δ). */
  function gaitMarkOf(sweep) {
    const g = state.gaitMark;
    return g && { amplitude: g.amplitude, value: g.geometric ? g.geometric[sweep.measure] : null };
  }

  /** Redraw the performance plot at the next animation frame: RFT points arriving together
   *  cost one draw (a plot is ~20 ms of main-thread work). */
  function redrawPerformance() {
    if (state.performanceFrame) return;
    state.performanceFrame = requestAnimationFrame(() => {
      state.performanceFrame = 0;
      const s = state.shownSweep;
      if (s) draw('performance plot', () => drawPerformance(gp, s, animalOf(state.preset), gaitMarkOf(s), band.shades(), state.observed));
    });
  }

  /** Geometric sweep + the RFT points known so far, as the performance panel reads it. */
  function sweepView(entry, sw) {
    const points = sw.curve.points.map((p) => ({
      amplitude: p.x, offset: 0, geometric: p.geometric, masked: p.masked,
      rft: entry.rft.get(JSON.stringify({ kind: 'offset', amplitude: p.x, offset: 0 }))?.rft ?? null,
    }));
    return { points, optimum: sw.curve.optimum, solver: entry.maps.solver, measure: sw.kind === 'sidewinding' ? 'bl' : 'dx' };
  }

  /** Δ of the gait `spec` from the ready field, into the table (runs on every move). */
  function showGeometric(entry, spec) {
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
    const rft = entry.rft.get(JSON.stringify(spec))?.rft ?? null;
    const directional = directionalShown(entry, spec);
    const estimate = (d) => d && gp.compare(d, rft ?? d);
    showPrediction({
      ...circleOf(spec), ...shown, rft, frame: entry.maps.frame, bracket, solver: entry.maps.solver,
      directional, estimates: { gm: estimate(shown.geometric), dir: estimate(directional.value), rft: estimate(rft) },
    });
    $('height-canvas').dataset.gait = JSON.stringify(spec);
    showFamily(entry, spec);
    return true;
  }

  /** The directional prediction of `spec` from the entry's sampled field (interpolation
   *  only, on every move), or why there is none yet. */
  function directionalShown(entry, spec) {
    const field = entry.directionalField;
    if (!field) return { value: null, ...(entry.directionalState ?? { state: 'none', note: '–' }) };
    try {
      return { value: entry.analysis.directional(field, spec), state: 'ready' };
    } catch (e) {
      return { value: null, state: 'error', note: `not available: ${e.message}` };
    }
  }

  /** Sample the entry's directional connection over the pool (once per model; its progress in
   *  the table's directional row), then show the gait's directional prediction. */
  async function runDirectional(entry, signal) {
    if (entry.directionalField) return;
    const show = () => state.entry === entry && showGeometric(entry, handles.spec());
    const sampling = (note) => {
      entry.directionalState = { state: 'sampling', note };
      show();
    };
    sampling('sampling the directional field…');
    try {
      await directionalOf(gp, pool, entry, {
        signal, onProgress: (done, total) => sampling(`sampling the directional field… ${done}/${total} rows`),
      });
      entry.directionalState = null;
      warnFailures('directional', entry.directionalField.info().solver);
      if (state.entry === entry && $('height-family').checked) redrawHeight();
    } catch (e) {
      entry.directionalState = isCancelled(e) ? null : { state: 'error', note: `not available: ${e.message}` };
    }
    show();
  }

  /** Direct RFT of the gait `spec` (after the geometric picture, cancellable). */
  async function runGaitRft(entry, spec) {
    const run = work.start('gait rft');
    if (entry.rft.has(JSON.stringify(spec))) return;
    const end = begin('rft');
    try {
      await rftOf(pool, entry, spec, { signal: run.signal });
      end();
      if (state.entry === entry && JSON.stringify(handles.spec()) === JSON.stringify(spec)) {
        showGeometric(entry, spec);
        warnFailures('rft', entry.rft.get(JSON.stringify(spec)).solver);
      }
    } catch (e) {
      end(isCancelled(e) ? undefined : e);
    }
  }

  /** True when the gait `spec` reaches beyond the grid of the analysis on screen. */
  const leavesGrid = (spec) => Boolean(state.entry) && extentOf(spec) > state.entry.params.range;

  /** A gait moved: its numbers from the ready field, and a warning once it left the grid. */
  function gaitMoved(spec) {
    if (!state.entry) return;
    showGeometric(state.entry, spec);
    if (leavesGrid(spec)) warn('gait', 'the gait leaves the grid: release to re-sample');
  }

  /** A gait was released: its direct RFT, or a new analysis when it left the grid. */
  function gaitCommitted(spec) {
    if (!state.entry) return;
    if (leavesGrid(spec)) {
      warn('gait', '');
      return onModel();
    }
    refreshPresetNote();
    runGaitRft(state.entry, spec);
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
    views.onHeight(entry.maps);
    document.body.dataset.analysis = entry.key;
    const maps = entry.maps;
    showHeightNumbers(maps, entry.params.range);
    warnFailures('analysis', maps.solver);
    warnAmbiguous(maps.ambiguous_nodes?.length ?? 0);
    warn('height plot', updateComponentChoices(maps) ? 'β components need frame mpc: showing x' : '');
    redrawHeight();
    await breathe();
    showGeometric(entry, handles.spec());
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
      const gait = handles.spec();
      const jobs = [rftOf(pool, entry, gait, { signal }).then(() => state.entry === entry && showGeometric(entry, handles.spec()))];
      const xs = entry.sweeps.get(JSON.stringify([sweep, readGait().amplitude]))?.curve.points.map((p) => p.x) ?? [];
      for (const x of xs) {
        const spec = { kind: 'offset', amplitude: x, offset: 0 };
        jobs.push(rftOf(pool, entry, spec, { signal }).then(() => {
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
      end(isCancelled(e) ? undefined : e);
    }
  }

  /** The head frame turns with the head's own swing, so the connection there is large and
   *  the first-order height-function prediction misses most of the motion (the paper uses the
   *  mean and minimum-perturbation frames): say so beside the numbers. */
  function warnFrame() {
    warn('frame', $('frame').value === 'head'
      ? 'head frame: this frame swings with the head, so the connection is large and the geometric (height-function) prediction can be far from direct RFT; the paper uses the mean or mpc frame'
      : '');
  }

  /** A model (or sweep) change: one analysis (cached by its parameters), then RFT. */
  async function onModel() {
    warnFrame();
    refreshPresetNote();
    views.onModel();
    work.start('gait rft');
    const run = work.start('analysis');
    const t0 = performance.now();
    const end = begin('analysis');
    let sweep;
    let entry;
    try {
      sweep = sweepOf();
      const described = analyses.describe(sweep);
      entry = analyses.cached(described.key);
      if (!entry) {
        entry = await analyses.build(described, {
          signal: run.signal,
          onProgress: (done, total) => work.current('analysis', run) && progress(done, total),
          onSampled: () => timing('sampling', performance.now() - t0),
          onChecking: () => work.current('analysis', run) && progress(0, 0),
        });
      }
      throwIfAborted(run.signal);
      await showAnalysis(entry, sweep);
      progress(1, 1);
      timing('geometric', performance.now() - t0);
      end();
    } catch (e) {
      if (work.current('analysis', run)) progress(1, 1);
      end(isCancelled(e) ? undefined : e);
      return;
    }
    const directional = runDirectional(entry, run.signal);
    await runSweepRft(entry, sweep, run.signal);
    if (work.current('analysis', run)) timing('update', performance.now() - t0);
    await directional;
    if (work.current('analysis', run) && entry.directionalField) timing('directional', performance.now() - t0);
  }

  function refreshPresetNote() {
    try {
      showAnimal(state.preset, state.preset ? presetChanges(state.preset) : []);
    } catch (e) {
      reportError('preset', e);
    }
  }

  /** The gait or an option changed on the same model: everything geometric again from the
   *  ready field (the sweeps follow the amplitude and the bracket), then the gait's RFT. */
  async function refresh() {
    let sweep;
    try {
      sweep = sweepOf();
    } catch {
      return onModel(); // which reports the refusal as the analysis' own error
    }
    if (!state.entry || analyses.describe(sweep).key !== state.entry.key) return onModel();
    // The analysis on screen is the current model's: an earlier refusal of the inputs is over.
    clearError('analysis');
    const end = begin('gait');
    try {
      await showAnalysis(state.entry, sweep);
      gaitCommitted(handles.spec()); // starts the RFT job before this one ends: no idle moment
      end();
    } catch (e) {
      end(e);
    }
  }

  function onPreset(name) {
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
    handles.setGait(circleState(readGait()));
    onModel();
  }

  /** The results on screen, for the exports (view.js). */
  function shownResults() {
    const e = state.entry;
    const spec = handles.spec();
    const prediction = e && {
      ...circleOf(spec), ...e.analysis.geometric(spec, readOptions().bracket),
      rft: e.rft.get(JSON.stringify(spec))?.rft ?? null, frame: e.maps.frame, solver: e.maps.solver,
      directional: directionalShown(e, spec).value,
    };
    return { pca: state.pca, height: e?.maps, heightRange: e?.params.range, sweep: state.shownSweep, prediction };
  }

  return {
    onModel, refresh, onPreset, redrawHeight, redrawPerformance, refreshPresetNote,
    gaitMoved, gaitCommitted, currentAnalysis, shownResults,
  };
}
