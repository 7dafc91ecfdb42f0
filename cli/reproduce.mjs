// `reproduce [--out DIR]`: the paper's figures and stated numbers, recomputed by geophase.
//
// Writes DIR/*.svg (plotters' SVG backend, via the `svg_line` / `svg_map` bindings) and DIR/*.json
// (the data of every figure), and DIR/../REPRODUCTION.md (default DIR = docs/reproduction):
// a table of every number the paper states beside geophase's, with the relative difference.
// Figure numbers follow the LaTeX source /work/shared/paper/rieser2024_geometric_phase.tex:
// Fig. 2 (PCA; the issue calls it Fig. 3), Fig. 5 A-D, Fig. 6E, Figs. 9-10, Figs. S1-S4.
// Model numbers (presets, ranges, measured displacements) come from the bindings; PAPER below
// holds only what the paper states about figures the presets do not describe.
import fs from 'node:fs';
import path from 'node:path';
import { plain, readerOf } from './io.mjs';
import { writeReport } from './report.mjs';

/** Nodes per axis for the height functions and curves (grid 21-121 changes GM by < 2 %). */
export const GRID = 31;
const POINTS = 12;

/** What the paper states outside Tables S1/S2 (figure captions and text), with its place. */
export const PAPER = {
  variance: [
    { system: 'C. elegans (swimming, Fig. 2A)', two_modes: 0.967, data: 'wormpose_sample_skeletons/skeletons_long.csv' },
    { system: 'S. scincus (Fig. 2B)', two_modes: 0.947 },
    { system: 'Ch. occipitalis subsurface (Fig. 2C)', two_modes: 0.576 },
    { system: 'Ch. occipitalis surface (Fig. 2D)', two_modes: 0.907 },
    { system: 'C. elegans turning (Fig. 6B)', two_modes: 0.672 + 0.172 },
    { system: 'Cr. cerastes sidewinding (Fig. 8A)', two_modes: 0.424 + 0.373 },
    { system: 'Cr. cerastes differential turn (Fig. 10B)', two_modes: 0.447 + 0.245 },
  ],
  printed_contact_b: 0.5, // SI "Changing substrate contact": "a = 15 and b = 0.5 are chosen so that ..."
  contact_fraction: 0.34, // SI "Changing substrate contact": "approximately 34% of the animal's body is on the ground"
  worm_turning_waves: 0.7, // Fig. 6D
  differential_turn_waves: 1.2, // Fig. 10D
  sharp_turn_deg: 90, // main text: "sharp differential turns (e.g., ~90° per cycle)"
  gradual_turn_deg: 20, // "gradual differential turns (e.g., less than 20° per cycle)"
};

const FIG5 = ['c-elegans', 'sandfish', 'shovelnose-subsurface', 'shovelnose-surface'];
const DATA = '../shared/data';

function writer(out) {
  fs.mkdirSync(out, { recursive: true });
  const written = [];
  return {
    written,
    json(name, value) {
      fs.writeFileSync(path.join(out, `${name}.json`), JSON.stringify(plain(value), null, 1) + '\n');
      written.push(`${name}.json`);
    },
    svg(name, text) {
      fs.writeFileSync(path.join(out, `${name}.svg`), text);
      written.push(`${name}.svg`);
    },
  };
}

const series = (c) => c.series[0].points;
const xs = (pts) => pts.map((p) => p.x);

/** Fig. 2 (iii): PCA of the real midline files we have. */
function pcaFigure(g, w) {
  const files = [
    ['C. elegans (wormpose sample)', `${DATA}/wormpose_sample_skeletons/skeletons_long.csv`],
    ['sea lamprey (Tytell)', `${DATA}/lamprey_midline_tytell/lampreydata.csv`],
  ];
  const out = [];
  for (const [label, file] of files) {
    if (!fs.existsSync(file)) continue;
    const r = g.pca([{ name: file, text: fs.readFileSync(file, 'utf8') }], { modes: 2 });
    const vf = Array.from(r.variance_fraction);
    out.push({ label, file, lambda_s: r.lambda_s, body_length: r.body_length, variance_fraction: vf.slice(0, 4), two_modes: vf[0] + vf[1], modes: plain(r.modes) });
    const s = (m) => m.map((_, j) => j / (m.length - 1));
    w.svg(`fig2_pca_${out.length}`, g.svg_line({
      title: `Fig. 2(iii) PCA modes: ${label}`, x_label: 's / L', y_label: 'mode',
      lines: plain(r.modes).map((m, i) => ({ label: `v${i + 1} (${(100 * vf[i]).toFixed(1)}%)`, x: s(m), y: m, color: i + 1 })),
    }));
  }
  w.json('fig2_pca', out);
  return out;
}

/** What the shared recordings show (`observe`), per gait cycle: the worm in its two files and
 *  the lamprey. Not in the paper: the comparison it makes, measured on files anyone can get. */
function observedRecordings(g, w) {
  const files = [
    ['C. elegans (WormPose sample, long CSV)', `${DATA}/wormpose_sample_skeletons/skeletons_long.csv`],
    ['C. elegans (the same skeletons, Tierpsy HDF5)', `${DATA}/hdf5_examples/tierpsy_featuresN.hdf5`],
    ['sea lamprey (Tytell, WCON)', `${DATA}/lamprey_midline_tytell/lamprey_midline.wcon`],
  ];
  const out = files.filter(([, file]) => fs.existsSync(file)).map(([label, file]) => {
    const r = plain(readerOf(g, {}, [file]).observe());
    return { label, file, frame: r.frame, cycles: r.cycles, template: r.template, displacement: r.displacement_per_cycle, forward: r.forward_per_cycle,
      rotation: r.rotation_per_cycle, frequency: r.frequency, time_unit: r.time_unit, slip: r.slip, reynolds: r.reynolds };
  });
  w.json('observed', out);
  return out;
}

/** Fig. 5 A-D and S1-S3: height function, performance curve, residual map per system. */
function fig5(g, w, presets) {
  const rows = [];
  FIG5.forEach((name, k) => {
    const p = presets[name];
    const letter = 'ABCD'[k];
    const to = Math.max(12, 1.5 * p.amplitude);
    const range = 1.2 * to;
    const h = g.height({ preset: name, range, grid: GRID });
    const c = g.curve({ preset: name, kind: 'amplitude', from: 1, to, points: POINTS, grid: GRID });
    const pts = series(c);
    const animal = { label: 'animal', x: p.amplitude, y: p.displacement, x_err: p.amplitude_sd ?? 0, y_err: p.displacement_sd };
    const fig = { title: `Fig. 5${letter}(ii) ${name}`, x_label: 'kappa_m lambda_s', y_label: 'dx (BL/cycle)',
      lines: [{ label: 'geometric', x: xs(pts), y: pts.map((q) => q.geometric.dx), color: 0 },
        { label: 'direct RFT', x: xs(pts), y: pts.map((q) => q.rft.dx), dashed: true, color: 1 }],
      crosses: [animal], shades: [] };
    const vary = p.ranges.filter((r) => r.name === 'drag_ratio').map((r) => `${r.name}=${r.lo}:${r.hi}:3`);
    let band = null;
    if (vary.length) {
      band = plain(g.curve_band({ preset: name, kind: 'amplitude', from: 1, to, points: POINTS, grid: GRID }, vary));
      fig.shades.push({ label: vary.join(', '), x: band.points.map((q) => q.x), lo: band.points.map((q) => q.band.geometric.bl.min), hi: band.points.map((q) => q.band.geometric.bl.max), color: 0 });
    }
    w.svg(`fig5${letter}_curve`, g.svg_line(fig));
    const map = (values, title, sequential = false) => ({ title, m: h.m, lo: -range, hi: range, values: Array.from(values), gaits: [{ amplitude: p.amplitude }], sequential });
    w.svg(`fig5${letter}_height`, g.svg_map(map(h.x, `Fig. 5${letter}(i) ${name}: x height function dA_x`)));
    const residual = Array.from(h.residual);
    if (k > 0) w.svg(`figS${k}_residual`, g.svg_map(map(residual, `Fig. S${k} ${name}: linearity-ansatz residual`, true)));
    const d = g.decompose({ preset: name, amplitude: p.amplitude, grid: GRID });
    rows.push({ name, amplitude: p.amplitude, measured: p.displacement, measured_sd: p.displacement_sd, curve: plain(c), band, decompose: plain(d),
      residual: { max: Math.max(...residual), mean: residual.reduce((a, b) => a + b, 0) / residual.length } });
    w.json(`fig5${letter}`, rows[rows.length - 1]);
  });
  return rows;
}

/** Fig. 6E: worm rotation per cycle against the offset x_c for drag ratios 1.5, 2, 2.5. */
function fig6e(g, w, presets) {
  const p = presets['c-elegans'];
  const c = plain(g.curve({ preset: 'c-elegans', waves: PAPER.worm_turning_waves, kind: 'offset', amplitude: p.amplitude, from: 0, to: 0.8 * p.amplitude, points: POINTS, drag_ratios: [1.5, 2, 2.5], grid: 41 }));
  const deg = (r) => (r * 180) / Math.PI;
  const lines = c.series.flatMap((s, i) => [
    { label: `GM d_a = ${s.drag_ratio}`, x: xs(s.points), y: s.points.map((q) => deg(q.geometric.dtheta)), color: i },
    { label: `RFT d_a = ${s.drag_ratio}`, x: xs(s.points), y: s.points.map((q) => deg(q.rft.dtheta)), dashed: true, color: i },
  ]);
  w.svg('fig6E_rotation', g.svg_line({ title: 'Fig. 6E C. elegans turning (n = 0.7)', x_label: 'offset x_c', y_label: 'rotation (deg/cycle)', lines }));
  w.json('fig6E', c);
  return c;
}

/** Figs. 9-10 and S4: sidewinding curves (default and calibrated contact), differential turns. */
function sidewinding(g, w, presets) {
  const p = presets.sidewinder;
  const calibrated = p.params.contact_b; // the preset's b for the text's 34 % mean contact
  const systems = Object.values(presets).filter((q) => q.params.substrate === 'sidewinding');
  const out = { calibrated_b: calibrated, systems: [] };
  const lines = [];
  const crosses = [];
  systems.forEach((q, i) => {
    const variants = q.name === 'sidewinder' ? [['b = 0.5 (as printed)', { contact_b: PAPER.printed_contact_b }], [`b = ${calibrated.toFixed(2)} (34% mean contact)`, {}]] : [['', {}]];
    for (const [label, extra] of variants) {
      const c = plain(g.curve({ preset: q.name, kind: 'sidewinding', from: 2, to: 12, points: 11, grid: GRID, ...extra }));
      const d = plain(g.decompose({ preset: q.name, amplitude: q.amplitude, grid: GRID, ...extra }));
      const pts = series(c);
      lines.push({ label: `GM ${q.name} ${label}`, x: xs(pts), y: pts.map((r) => r.geometric.bl), color: lines.length / 2 });
      lines.push({ label: `RFT ${q.name} ${label}`, x: xs(pts), y: pts.map((r) => r.rft.bl), dashed: true, color: (lines.length - 1) / 2 });
      out.systems.push({ name: q.name, label, params: extra, curve: c, decompose: d, measured: q.displacement, measured_sd: q.displacement_sd, track_angle: q.track_angle ?? null });
    }
    crosses.push({ label: `${q.name} animal`, x: q.amplitude, y: q.displacement, x_err: q.amplitude_sd ?? 0, y_err: q.displacement_sd, color: i + 2 });
  });
  w.svg('fig9_sidewinding', g.svg_line({ title: 'Fig. 9C sidewinding: sqrt(dx^2 + dy^2) per cycle', x_label: 'kappa_m lambda_s', y_label: 'BL/cycle', lines, crosses, width: 640, height: 420 }));
  const h = g.height({ preset: 'sidewinder', range: 1.2 * 12, grid: GRID });
  const residual = Array.from(h.residual);
  out.residual = { max: Math.max(...residual), mean: residual.reduce((a, b) => a + b, 0) / residual.length };
  w.svg('figS4_residual', g.svg_map({ title: `Fig. S4 sidewinder (b = ${calibrated.toFixed(2)}): linearity-ansatz residual`, m: h.m, lo: -14.4, hi: 14.4, values: Array.from(h.residual), gaits: [{ amplitude: p.amplitude }], sequential: true }));
  w.svg('fig9B_height_y', g.svg_map({ title: 'Fig. 9B sidewinder y height function', m: h.m, lo: -14.4, hi: 14.4, values: Array.from(h.y), gaits: [{ amplitude: p.amplitude }] }));
  const turn = plain(g.curve({ preset: 'sidewinder', waves: PAPER.differential_turn_waves, kind: 'offset', amplitude: p.amplitude, from: -0.8 * p.amplitude, to: 0.8 * p.amplitude, points: 9, grid: GRID }));
  const deg = (r) => (r * 180) / Math.PI;
  const tp = series(turn);
  w.svg('fig10E_differential_turn', g.svg_line({ title: 'Fig. 10E differential turn (n = 1.2)', x_label: 'w1 offset x_c', y_label: 'rotation (deg/cycle)',
    lines: [{ label: 'geometric', x: xs(tp), y: tp.map((q) => deg(q.geometric.dtheta)), color: 0 }, { label: 'direct RFT', x: xs(tp), y: tp.map((q) => deg(q.rft.dtheta)), dashed: true, color: 1 }] }));
  out.differential_turn = turn;
  w.json('fig9_fig10', out);
  return out;
}

/** The C. elegans gap: the preset against every convention that could double its prediction. */
function wormGap(g, presets, w) {
  const p = presets['c-elegans'];
  const n = p.waves;
  const run = (label, extra) => {
    const r = g.predict({ preset: 'c-elegans', amplitude: p.amplitude, grid: GRID, ...extra });
    return { label, params: extra, geometric: r.geometric.bl, rft: r.rft.bl };
  };
  const rows = [
    run(`preset: d_a = ${p.params.drag_ratio}, n = ${n}, κ_mλ_s = ${p.amplitude}, mean frame`, {}),
    run(`amplitude read as κ_m L (κ_mλ_s = ${(p.amplitude / n).toFixed(1)})`, { amplitude: p.amplitude / n }),
    run(`amplitude read as κ_m λ_s with λ_s = n L (κ_mλ_s = ${(p.amplitude * n).toFixed(1)})`, { amplitude: p.amplitude * n }),
    run('λ_s = L (n = 1)', { waves: 1 }),
    run('n − sd (0.63)', { waves: 0.63 }),
    run('n + sd (0.83)', { waves: 0.83 }),
    run('κ_mλ_s + sd (9.0)', { amplitude: 9.0 }),
    run('head frame', { frame: 'head' }),
    run('minimum-perturbation frame', { frame: 'mpc' }),
    run('d_a = 2.0', { drag_ratio: 2 }),
    run('d_a = 2.5', { drag_ratio: 2.5 }),
  ];
  // The drag ratio at which direct RFT gives the animal's mean (bisection; bl grows with d_a).
  let [lo, hi] = [1.5, 3];
  for (let i = 0; i < 12; i++) {
    const mid = (lo + hi) / 2;
    if (g.predict({ preset: 'c-elegans', amplitude: p.amplitude, grid: 21, drag_ratio: mid }).rft.bl < p.displacement) lo = mid;
    else hi = mid;
  }
  rows.push(run(`d_a that matches the animal's ${p.displacement} (${((lo + hi) / 2).toFixed(2)})`, { drag_ratio: (lo + hi) / 2 }));
  w.json('c_elegans_gap', rows);
  return rows;
}

export function reproduce(g, out) {
  const w = writer(out);
  const presets = Object.fromEntries(g.presets().map((p) => [p.name, p]));
  const results = {
    pca: pcaFigure(g, w),
    fig5: fig5(g, w, presets),
    fig6e: fig6e(g, w, presets),
    sidewinding: sidewinding(g, w, presets),
    worm: wormGap(g, presets, w),
    observed: observedRecordings(g, w),
    grid: GRID,
  };
  const report = writeReport(results, presets, PAPER, out);
  return { out, files: w.written, report };
}

export const REPRODUCE = {
  reproduce: {
    synopsis: 'reproduce [--out DIR]',
    about: "recomputes the paper's figures (SVG + JSON in DIR, default docs/reproduction) and writes DIR/../REPRODUCTION.md, the table of every number the paper states beside geophase's",
    flags: ['out'],
    required: [],
    run: (g, p) => reproduce(g, p.out ?? 'docs/reproduction'),
    // Its only flag is the output directory, which run creates; nothing to check beforehand.
    check: () => null,
  },
};
