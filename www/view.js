// The view panels: the shape-space, curves, optimiser and animation panels (computed in a
// worker, drawn by Rust), the exports of every plot and result, the per-preset examples,
// collapsible panels and the view state in the URL hash and localStorage (state.js). Panels
// below the fold compute and draw when they come into view (visibility.js). The link names
// loaded files only with *include file names in links*; *forget loaded files* removes every
// kept file from this browser and their names from the link at once.
//
// createViews(ctx) is called once by main.js after the controls exist; ctx: gp, worker (a
// rpc.js Compute), visibility (visibility.js), band (panels/band.js), controls (controls.js),
// status (status.js), budget (budget.js), results() (update.js shownResults), loadFiles(files,
// name), usePreset(name), inFrame(animation, gait). It returns `start` ({files, source,
// preset} to start from) and the hooks: onPca(files) after each PCA; onHeight(height) after
// each height function; onModel() after each model or gait change; onSource(files, name)
// when the data changes; redraw() after a resize.
import { newest } from './protocol.js';
import { drawing } from './app.js';
import { addExports } from './export.js';
import { loadView, saveView, saveFiles, loadFiles, forgetFiles, LOADED } from './state.js';
import * as shape from './panels/shape.js';
import * as curves from './panels/curves.js';
import * as optimum from './panels/optimum.js';
import * as animation from './panels/animation.js';
import { svgHeight } from './panels/height.js';
import { svgPerformance } from './panels/performance.js';
import { $, $$ } from './dom.js';

/** The panels that compute only when in view (visibility.js). */
export const PANELS = ['shape', 'curves', 'optimum', 'animation'];

/** A CSV cell: the number, or empty where it is withheld (masked) or not computed yet. */
const finiteOr = (v) => (Number.isFinite(v) ? v : '');
const jsonOf = (result, params) => ({ result, params });
const EXAMPLE = 'built-in example';
/** True when `source` names files the user loaded (not the built-in or an animal's example). */
const isLoaded = (source) => source !== EXAMPLE && !source.startsWith('example: ');

export function createViews(ctx) {
  const { gp, worker, band, controls, status } = ctx;
  const { setGait, applyPreset } = controls;
  const { begin, reportError } = status;
  const drawWith = drawing(status).draw;
  const whenVisible = ctx.visibility.whenVisible;
  const data = { pca: null, height: null, curves: {}, optimum: null, animation: null, params: {} };
  const runs = newest();
  let source = EXAMPLE;

  /** Newest-wins job in the view worker; `kind` shows in the status area (and in the question
   *  before a run beyond the work budget, budget.js). */
  async function job(kind, type, payload, done) {
    const run = runs.start(kind);
    const end = begin(kind);
    try {
      const value = await worker.call(type, ctx.budget.budgeted(type, payload, kind), run.signal);
      data.params[kind] = payload;
      done(value);
      end();
    } catch (e) {
      end(runs.current(kind, run) ? e : undefined);
    }
  }

  /** Draws plot `kind` on its canvas (#KIND-canvas, the animation's #body-canvas). */
  const draw = (kind, fn) => drawWith(`${kind} plot`, fn, $(`${kind}-canvas`) ?? $('body-canvas'));
  const player = animation.createAnimation({ draw: (n) => data.animation && draw('animation', () => animation.drawBody(gp, data.animation, n)), onStep: () => save() });

  const model = () => controls.readModel();
  function gaitOrNull() {
    try {
      return controls.readGait();
    } catch {
      return null;
    }
  }

  // ---------- runs ----------
  function runShape(files) {
    let reading;
    try {
      reading = controls.readReading();
    } catch {
      return; // the data panel's own PCA reports the invalid field
    }
    job('shape space', 'pca', { files, opts: { ...reading, ...shape.PCA_EXTRAS } }, (pca) => {
      data.pca = pca;
      shape.showShapeNumbers(pca);
      redrawShape();
    });
  }

  function redrawShape() {
    if (!data.pca) return;
    for (const name of shape.PLOTS) draw(name, () => shape.drawShape(gp, data.pca, name));
  }

  function runCurves() {
    const gait = gaitOrNull();
    if (!gait) return;
    for (const name of curves.PLOTS) {
      job(`${name} curve`, 'curve', curves.curveParams(name, model(), gait, controls.readGrid()), (c) => {
        data.curves[name] = c;
        curves.showCurveNumbers(c, name);
        draw(name, () => curves.drawCurve(gp, c, name));
      });
    }
  }

  function runOptimum() {
    const gait = gaitOrNull();
    if (!gait) return;
    const params = { ...model(), ...gait, ...controls.readOptions(), objective: $('objective').value, grid: controls.readGrid() };
    job('optimiser', 'optimize', params, (opt) => {
      data.optimum = opt;
      optimum.showOptimumNumbers(opt);
      redrawOptimum();
    });
  }

  function redrawOptimum() {
    const gait = gaitOrNull();
    if (!data.optimum || !data.height || !gait) return;
    draw('optimum', () => optimum.drawOptimum(gp, data.height, data.optimum, gait, { quiver: $('quiver').checked }));
  }

  function runAnimation(at = 0) {
    const gait = gaitOrNull();
    if (!gait) return;
    job('animation', 'animation', { ...model(), ...gait }, (a) => {
      data.animationRaw = { a, gait };
      data.animation = ctx.inFrame(a, gait);
      player.setAnimation(data.animation, at);
    });
  }

  // ---------- exports ----------
  function exportsFor(panelEl, name, plot, result) {
    const bar = document.createElement('p');
    bar.className = 'export-bar';
    panelEl.append(bar);
    addExports(bar, name, { plot, result, version: () => gp.version(), onError: (e) => reportError(`${name} export`, e) });
  }

  function wireExports() {
    const r = () => ctx.results();
    // Existing panels: modes, height, performance.
    exportsFor($('data-panel'), 'modes', {
      canvas: $('modes-canvas'), svg: (w, h) => gp.plot_modes({ width: w, height: h }, r().pca),
    }, () => r().pca && {
      csv: { header: ['s', ...r().pca.modes.map((_, k) => `v${k + 1}`)], rows: r().pca.modes[0].map((_, j) => [j / (r().pca.modes[0].length - 1), ...r().pca.modes.map((m) => m[j])]), meta: { variance_fraction: r().pca.variance_fraction, source } },
      json: jsonOf(r().pca, { source, format: $('format').value }),
    });
    exportsFor($('height-panel'), 'height', {
      canvas: $('height-canvas'),
      svg: (w, h) => svgHeight(gp, r().height, controls.readComponent(), controls.readGait(), w, h),
    }, () => r().height && {
      csv: heightCsv(r().height),
      json: jsonOf(r().height, { ...model(), grid: controls.readGrid(), range: r().heightRange }),
    });
    exportsFor($('performance-panel'), 'performance', {
      canvas: $('performance-canvas'),
      svg: (w, h) => svgPerformance(gp, r().sweep, w, h, band.shades()),
    }, () => r().prediction && {
      csv: {
        header: ['amplitude', 'offset', 'geometric_dx', 'geometric_dy', 'geometric_dtheta', 'geometric_bl', 'rft_dx', 'rft_dy', 'rft_dtheta', 'rft_bl', 'masked'],
        rows: [r().prediction, ...(r().sweep?.points ?? [])].map((p) => [p.amplitude ?? '', p.offset ?? '',
          ...['dx', 'dy', 'dtheta', 'bl'].map((k) => finiteOr(p.geometric?.[k])), ...['dx', 'dy', 'dtheta', 'bl'].map((k) => finiteOr(p.rft?.[k])), p.masked ?? 0]),
        meta: { first_row: 'the prediction at the chosen gait; then the sweep', solver: r().prediction.solver, sweep_solver: r().sweep?.solver },
      },
      json: jsonOf({ prediction: r().prediction, sweep: r().sweep }, { ...model(), ...controls.readGait(), ...controls.readOptions(), grid: controls.readGrid() }),
    });
    for (const name of shape.PLOTS) {
      exportsFor($(`${name}-box`), name, {
        canvas: shape.canvas(name), svg: (w, h) => shape.svgShape(gp, data.pca, name, w, h),
      }, () => data.pca && { csv: shape.shapeCsv(data.pca, name), json: jsonOf(data.pca, data.params['shape space']) });
    }
    for (const name of curves.PLOTS) {
      exportsFor($(`${name}-box`), name, {
        canvas: curves.canvas(name), svg: (w, h) => gp.plot_curve({ width: w, height: h }, data.curves[name]),
      }, () => data.curves[name] && { csv: curves.curveCsv(data.curves[name]), json: jsonOf(data.curves[name], data.params[`${name} curve`]) });
    }
    exportsFor($('optimum-panel'), 'optimum', {
      canvas: optimum.canvas(), svg: (w, h) => gp.plot_optimum({ width: w, height: h }, data.height, data.optimum, controls.readGait(), { quiver: $('quiver').checked }),
    }, () => data.optimum && { csv: optimum.optimumCsv(data.optimum), json: jsonOf(data.optimum, data.params.optimiser) });
    exportsFor($('animation-panel'), 'animation', {
      canvas: animation.canvas(), svg: (w, h) => gp.plot_body({ width: w, height: h }, data.animation, animation.step()),
    }, () => data.animation && { csv: animation.animationCsv(data.animation), json: jsonOf(data.animation, data.params.animation) });
  }

  function heightCsv(h) {
    const rows = [];
    const m = h.m;
    for (let i = 0; i < m; i++) for (let j = 0; j < m; j++) {
      const k = i * m + j;
      rows.push([h.w1[i], h.w2[j], h.x[k], h.y[k], h.theta[k], h.total.x[k], h.total.y[k], h.total.theta[k]]);
    }
    return { header: ['w1', 'w2', 'x', 'y', 'theta', 'total_x', 'total_y', 'total_theta'], rows, meta: { frame: JSON.stringify(h.frame), solver: h.solver } };
  }

  // ---------- state ----------
  function currentView() {
    const open = {};
    for (const d of $$('details.collapse')) open[d.id] = d.open;
    return {
      model: model(), gait: gaitOrNull(), grid: $('grid').value, bracket: $('bracket').checked,
      preset: $('preset').value, component: $('component').value, format: $('format').value, source: linkSource(),
      likelihood: $('min-likelihood').value,
      ...($('link-names').checked ? { names: true } : {}),
      panels: {
        open, objective: $('objective').value, quiver: $('quiver').checked, step: animation.step(),
        heightQuiver: $('height-quiver').checked, band: band.choice(),
      },
    };
  }

  /** The source as the link states it: loaded files' names only when the user asked. */
  const linkSource = () => (isLoaded(source) && !$('link-names').checked ? LOADED : source);

  let saveTimer = 0;
  /** The view into the hash now; when a control holds an invalid value, the saved view with
   *  its source replaced (so that names leave the link whatever the controls hold). */
  function saveNow() {
    clearTimeout(saveTimer);
    try {
      saveView(currentView());
    } catch {
      const v = loadView();
      if (v) saveView({ ...v, source: linkSource(), names: $('link-names').checked || undefined });
    }
  }

  function save() {
    clearTimeout(saveTimer);
    saveTimer = setTimeout(() => {
      try {
        saveView(currentView());
      } catch {
        // a control holds an invalid value: keep the last saved view
      }
    }, 200);
  }

  /** Puts the saved view into the controls; returns what main.js needs to start from it. */
  function restore(v) {
    if (!v) return {};
    if (v.model?.substrate) {
      applyPreset({ params: v.model, values: v.model, waves: v.model.waves, amplitude: v.gait?.amplitude ?? Number($('amplitude').value) });
      if (v.model.frame) $('frame').value = v.model.frame;
    }
    if (v.gait) setGait(v.gait);
    if (v.grid) $('grid').value = v.grid;
    $('bracket').checked = Boolean(v.bracket);
    if (v.preset !== undefined) $('preset').value = v.preset;
    if (v.component) $('component').value = v.component;
    if (v.format) $('format').value = v.format;
    if (v.likelihood) $('min-likelihood').value = v.likelihood;
    const p = v.panels ?? {};
    for (const [id, open] of Object.entries(p.open ?? {})) if ($(id)) $(id).open = open;
    if (p.objective) $('objective').value = p.objective;
    $('quiver').checked = Boolean(p.quiver);
    $('height-quiver').checked = Boolean(p.heightQuiver);
    $('link-names').checked = Boolean(v.names);
    band.restore(p.band);
    restoredStep = p.step ?? 0;
    return { preset: v.preset || null, ...sourceFiles(v.source) };
  }
  let restoredStep = 0;

  /** Files of a saved source: a preset example, kept file text, or (not available) the example. */
  function sourceFiles(name) {
    if (!name || name === EXAMPLE) return { files: null, source: EXAMPLE };
    const m = name.match(/^example: (.+)$/);
    if (m) return { files: exampleFiles(m[1]), source: name };
    const kept = loadFiles(name);
    if (kept) return { files: kept, source: kept.map((f) => f.name).join(', ') };
    $('state-note').textContent = `${name === LOADED ? 'the loaded files are' : `${name} is`} not stored in this browser: showing the built-in example; load the file again`;
    return { files: null, source: EXAMPLE };
  }

  /** "forget loaded files": no kept file in this browser, no file name in the link, at once;
   *  loaded files on screen give way to the built-in example. */
  function forget() {
    const shown = isLoaded(source);
    forgetFiles();
    if (shown) source = EXAMPLE;
    saveNow();
    $('state-note').textContent = '';
    $('forget-note').textContent = `forgotten: this browser keeps no loaded file and the link names none${shown ? '; showing the built-in example' : ''}`;
    if (shown) ctx.loadFiles(null, EXAMPLE);
  }

  function exampleFiles(preset) {
    return [{ name: `${preset}-example.csv`, text: gp.preset_example(preset) }];
  }

  function onSource(files, name) {
    source = name;
    if (files) {
      $('state-note').textContent = `${name}: ${saveFiles(files)}`;
      $('forget-note').textContent = '';
    }
    else {
      forgetFiles();
      $('state-note').textContent = '';
    }
    if (!name.startsWith('example: ')) $('example-preset').value = '';
    save();
  }

  function onPca(files) {
    whenVisible('shape', 'run', () => runShape(files));
  }

  function onHeight(height) {
    data.height = height;
    whenVisible('optimum', 'draw', redrawOptimum);
    // The animation may have arrived before this analysis: put it in the analysis' frame now.
    if (data.animationRaw) {
      data.animation = ctx.inFrame(data.animationRaw.a, data.animationRaw.gait);
      player.setAnimation(data.animation, animation.step());
    }
  }

  function onModel() {
    whenVisible('curves', 'run', runCurves);
    whenVisible('optimum', 'run', runOptimum);
    const at = restoredStep;
    whenVisible('animation', 'run', () => runAnimation(at));
    restoredStep = 0;
    save();
  }

  function redraw() {
    whenVisible('shape', 'draw', redrawShape);
    whenVisible('curves', 'draw', () => {
      for (const name of curves.PLOTS) if (data.curves[name]) draw(name, () => curves.drawCurve(gp, data.curves[name], name));
    });
    whenVisible('optimum', 'draw', redrawOptimum);
    whenVisible('animation', 'draw', () => data.animation && draw('animation', () => animation.drawBody(gp, data.animation, animation.step())));
  }

  // ---------- wiring ----------
  const select = $('example-preset');
  for (const p of gp.presets()) select.append(new Option(`${p.name} example`, p.name));
  select.addEventListener('change', () => {
    if (!select.value) return;
    try {
      // The example is the animal's data: the model follows with the animal's preset.
      ctx.loadFiles(exampleFiles(select.value), `example: ${select.value}`);
      ctx.usePreset?.(select.value);
    } catch (e) {
      reportError('example', e);
    }
  });
  $('objective').addEventListener('change', () => { whenVisible('optimum', 'run', runOptimum); save(); });
  $('quiver').addEventListener('change', () => { whenVisible('optimum', 'draw', redrawOptimum); save(); });
  for (const d of $$('details.collapse')) d.addEventListener('toggle', save);
  for (const ev of ['input', 'change']) $('controls').addEventListener(ev, save);
  for (const id of ['component', 'height-quiver', 'band-controls']) $(id).addEventListener('change', save);
  $('link-names').addEventListener('change', saveNow);
  $('forget-files').addEventListener('click', forget);
  wireExports();
  const restored = restore(loadView());
  source = restored.source ?? source;
  const start = { files: restored.files ?? null, source, preset: restored.preset ?? null };

  return { start, onSource, onPca, onHeight, onModel, redraw };
}
