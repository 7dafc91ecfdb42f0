// geophase page: start-up and the data. Loads the wasm, starts the compute worker and the
// pool, wires the controls and panels to gait.js (the gait and its prediction) and update.js
// (one analysis per model, sampled over the pool, and everything it shows); the Rust plot
// functions draw on the main thread (the same wasm, web build).
//
// On first load, without a click: example_csv -> pca (template, projections, cycles) ->
// eigenmodes; the model's analysis -> height maps with the gait handles, the prediction of the
// gait, the amplitude sweep and the turning sweep; then direct RFT of the gait and of the
// sweep, "computing…" until each arrives. A newer change cancels older work (AbortSignal);
// cancel keeps the previous result. Every failure shows up in the status area.
import init, * as gp from './pkg/geophase.js';
import { Compute, shareWasmModule } from './rpc.js';
import { compileWasm } from './wasm.js';
import { registerOffline } from './offline.js';
import { initHelp } from './help.js';
import { Pool } from './pool.js';
import { Analyses } from './analysis.js';
import { GaitHandles } from './gait-handles.js';
import { observedPath } from './observed.js';
import { onCanvasResize } from './canvas.js';
import { makeCatalogue } from './catalogue.js';
import { begin, reportError, clearError, onCancel } from './status.js';
import { budgeted } from './budget.js';
import { initControls, readModel, readGait, readGrid, readComponent, readOptions, setPresets } from './controls.js';
import { initDataPanel, format, setSource, showWarnings } from './panels/data.js';
import { showPcaNumbers, drawModes } from './panels/modes.js';
import { showTemplate, initTemplate } from './panels/template.js';
import { initSpecies } from './panels/species.js';
import { initDecomposition } from './panels/decomposition.js';
import * as band from './panels/band.js';
import * as view from './view.js'; // issue 13: view panels, exports, state (hooks marked `view.`)
import { app, state, $, draw } from './app.js';
import { circleOfControls, onHandleMove, onHandleCommit, onGait, onGaitMode, onTemplate } from './gait.js';
import { redrawHeight, redrawPerformance, onModel, refresh, onPreset, shownResults, currentAnalysis } from './update.js';

const EXAMPLE = {}; // example_csv defaults: the built-in serpenoid example

async function runPca() {
  const gen = ++state.pcaGen;
  const end = begin('pca');
  try {
    let files = state.files;
    if (!files) {
      state.exampleText ??= await app.compute.call('example_csv', EXAMPLE);
      files = [{ name: 'example.csv', text: state.exampleText }];
    }
    const opts = { format: format(), include_template: true, include_projections: true, include_cycles: true };
    const pca = await app.compute.call('pca', { files, opts });
    if (gen !== state.pcaGen) return end() ?? false;
    state.pca = pca;
    showPcaNumbers(pca);
    showWarnings(pca);
    showTemplate(pca);
    $('gait-mode').querySelector('[value=observed]').disabled = !observedPath(pca);
    draw('modes plot', () => drawModes(app.gp, pca));
    view.onPca(files);
    end();
    return true;
  } catch (e) {
    end(gen === state.pcaGen ? e : undefined);
    return false;
  }
}

function cancelWork() {
  state.work?.abort();
  state.rftWork?.abort();
}

function redrawAll() {
  if (state.pca) draw('modes plot', () => drawModes(app.gp, state.pca));
  redrawHeight();
  redrawPerformance();
  view.redraw();
}

/** True when the browser validates a module with one 128-bit SIMD instruction (the build
 *  uses simd128: .cargo/config.toml), so that an old browser is told why the page cannot run. */
function hasWasmSimd() {
  // (module (func (result v128) i32.const 0 i8x16.splat i8x16.popcnt))
  const bytes = [0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0, 10, 10, 1, 8, 0, 65, 0, 253, 15, 253, 98, 11];
  return WebAssembly.validate(new Uint8Array(bytes));
}

async function main() {
  window.addEventListener('error', (e) => reportError('page', e.error ?? e.message));
  window.addEventListener('unhandledrejection', (e) => reportError('page', e.reason));
  initHelp();
  const end = begin('wasm');
  try {
    const module = await compileWasm(new URL('./pkg/geophase_bg.wasm', import.meta.url));
    await init({ module_or_path: module });
    shareWasmModule(module);
    app.gp = gp;
    $('version').textContent = app.gp.version();
    end();
  } catch (e) {
    console.error('geophase: cannot load the wasm', e);
    end(new Error(hasWasmSimd()
      ? `cannot load www/pkg/geophase_bg.wasm (run \`make build\`): ${e.message}`
      : 'this browser has no WebAssembly SIMD, which geophase needs (Chrome or Edge 91+, Firefox 89+, Safari 16.4+)'));
    return;
  }
  app.compute = new Compute();
  app.pool = new Pool();
  document.body.dataset.workers = String(app.pool.size);
  app.analyses = new Analyses(app.gp, app.pool);
  app.handles = new GaitHandles($('height-canvas'), { onChange: onHandleMove, onCommit: onHandleCommit });
  initControls({
    catalogue: makeCatalogue(app.gp.substrates()),
    onModel,
    onGait,
    onOptions: refresh,
    onPreset,
    onComponent: redrawHeight,
  });
  $('gait-mode').addEventListener('change', (e) => onGaitMode(e.target.value));
  onCancel(cancelWork);
  try {
    state.presets = app.gp.presets();
    setPresets(state.presets);
  } catch (e) {
    reportError('presets', e);
  }
  // The source label changes only once the new files have loaded: a failed load keeps the
  // previous data, its label and its modes.
  const loadFiles = async (files, name) => {
    clearError('files'); // a new load supersedes the refusal of the previous one
    const previous = state.files;
    state.files = files;
    if (await runPca()) {
      setSource(name);
      view.onSource(files, name);
    } else if (state.files === files) state.files = previous;
  };
  const usePreset = (name) => { $('preset').value = name; onPreset(name); };
  const start = view.init({ gp: app.gp, readModel, readGait, readGrid, readOptions, readComponent, results: shownResults, loadFiles, usePreset,
    // The animation in the model's frame (mpc: the analysis' β; see Analysis.in_frame).
    inFrame: (a, g) => currentAnalysis()?.analysis.in_frame(a, g.amplitude, g.offset) ?? a });
  state.files = start.files;
  setSource(start.source);
  state.preset = state.presets.find((p) => p.name === start.preset) ?? null;
  initDataPanel({
    onFiles: (files) => loadFiles(files, files.map((f) => f.name).join(', ')),
    onExample: () => loadFiles(null, 'built-in example'),
    onFormat: () => runPca(),
    onError: (e) => reportError('files', e),
  });
  initTemplate({ onUse: onTemplate });
  // Worker calls of the panels, asked first beyond the work budget (budget.js).
  const runFor = (who) => (type, payload) => app.compute.call(type, budgeted(app.gp, type, payload, who));
  initDecomposition({ run: runFor('decomposition'), params: () => ({ ...readModel(), ...readGait(), ...readOptions(), grid: readGrid() }), onError: (e) => reportError('decomposition', e) });
  band.initBand({ run: runFor('band'), presets: () => state.presets, preset: () => state.preset, onBand: redrawPerformance });
  initSpecies({ gp: app.gp, run: runFor('species panel'), presets: () => state.presets, onError: (e) => reportError('species', e) });
  onCanvasResize(document.querySelectorAll('canvas'), redrawAll);
  app.handles.setGait(circleOfControls());
  runPca();
  await onModel();
  registerOffline();
}

main();

