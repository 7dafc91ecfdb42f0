// Every CLI flag once: name -> { key in the binding's parameter object, type, arg, help },
// and every substrate with the flags of its force law. Adding a flag or substrate is adding a
// row; existing rows never change meaning.
import { T, UsageError, shown } from './types.mjs';
import { CATALOGUE, OPTIONS, PCA_CHOICES } from './bindings.mjs';
import { idOf, makeCatalogue } from '../www/catalogue.js';

const f = (key, type, arg, help) => ({ key, type, arg, help });
/** The key, type and arg of a `pca` option whose names the bindings list (`pca_choices`). */
const choices = (key) => [key, T.oneOf(...(PCA_CHOICES?.[key] ?? [])), (PCA_CHOICES?.[key] ?? []).join('|')];
const flagOf = idOf;

/** Help text of a catalogue entry: description, range, unit and default. */
export function catalogueHelp(p) {
  const unit = p.unit ? ` ${p.unit}` : '';
  const range = `${p.min_exclusive ? '(' : '['}${p.min}, ${p.max}]`;
  const dflt = Number.isFinite(p.default) ? `, default ${p.default}${unit}` : '';
  return `${p.description} (in ${range}${unit}${dflt})`;
}

/** The parser of a catalogue entry's value, checked against the entry's range (and, for
 *  a count, that it is whole) as it is parsed; `each` for one value of a list. */
function inCatalogueRange(p, each = '') {
  const whole = p.key === 'segments' || p.key === 'directions';
  const range = `${p.min_exclusive ? '(' : '['}${p.min}, ${p.max}]${p.unit ? ` ${p.unit}` : ''}`;
  return (raw, flag) => {
    const v = T.real(raw, flag);
    const low = p.min_exclusive ? v > p.min : v >= p.min;
    if (!low || v > p.max || (whole && !Number.isInteger(v))) {
      throw new UsageError(`invalid value for --${flag}: ${shown(raw)} (${each}must be in ${range}${whole ? ', a whole number' : ''}: ${p.description})`);
    }
    return v;
  };
}

/** A flag of a catalogue entry, checked against the entry's range as it is parsed; a key that
 *  laws share with different ranges (`shared`) only as a number here, against the chosen law's
 *  range by checkLawRanges (or by the bindings, for a preset's law). */
function catalogueFlag(p, arg = p.key.startsWith('mu') ? 'mu' : 'x') {
  return f(p.key, p.shared ? T.real : inCatalogueRange(p), arg, catalogueHelp(p));
}

/** The accepted [lo, hi] of the bounded options outside the catalogue
 *  (`analysis_options().ranges`, each the constant its Rust check reads), or null without a build. */
const RANGES = OPTIONS?.ranges ?? null;
/** An integer flag in the bindings' range `r` (a count without a build), its range in the help. */
const counted = (key, r, arg, help) => f(key, r ? T.between(...r) : T.count, arg, r ? `${help} (${r.join('..')})` : help);

const catalogue = CATALOGUE ? makeCatalogue(CATALOGUE) : null;
const lawFlags = (s) => s.params.map((p) => flagOf(p.key));
const SIDEWINDING_FLAGS = catalogue
  ? [...new Set(['base-substrate', ...lawFlags(catalogue.byName('sidewinding')), ...catalogue.laws.flatMap(lawFlags), 'mu'])]
  : [];

/** Every substrate with its description and the flags of its law (from the catalogue). */
export const SUBSTRATES = Object.fromEntries((catalogue?.substrates ?? []).map((s) => [
  s.name,
  {
    about: `${s.description} (${s.source})`,
    params: s.params,
    flags: s.name === 'sidewinding' ? SIDEWINDING_FLAGS : [...lawFlags(s), ...(s.params.some((p) => p.key.startsWith('mu_')) ? ['mu'] : [])],
  },
]));

/** Every catalogue parameter once; a key that several laws share (depth, weight, μ) gets the
 *  union of their ranges here, and the chosen law's own range is checked by the bindings. */
function unionByKey(params) {
  const out = new Map();
  for (const p of params) {
    const q = out.get(p.key);
    if (!q) out.set(p.key, { ...p });
    else {
      if (q.min !== p.min || q.max !== p.max || q.min_exclusive !== p.min_exclusive) q.shared = true;
      if (p.min < q.min || (p.min === q.min && !p.min_exclusive)) Object.assign(q, { min: p.min, min_exclusive: p.min_exclusive });
      q.max = Math.max(q.max, p.max);
      if (q.description !== p.description) q.description = `${p.key.replace(/_/g, ' ')} (see the substrate's own range)`;
    }
  }
  return [...out.values()];
}

/** Flags of every catalogue parameter (law parameters, the `mu` shorthand, the body). */
const CATALOGUE_FLAGS = catalogue
  ? Object.fromEntries(unionByKey([...catalogue.substrates.flatMap((s) => s.params), catalogue.raw.mu, ...catalogue.raw.body])
    .map((p) => [flagOf(p.key), catalogueFlag(p)]))
  : {};

/** --drag-ratios: each value in the viscous drag ratio's catalogue range. */
const dragRatioEntry = catalogue?.byName('viscous')?.params.find((p) => p.key === 'drag_ratio');
const dragRatios = (raw, flag) => raw.split(',').map((x) => (dragRatioEntry ? inCatalogueRange(dragRatioEntry, 'each value ') : T.positive)(x, flag));

export const FLAGS = {
  substrate: f('substrate', T.oneOf(...Object.keys(SUBSTRATES)), 'S', `substrate (${Object.keys(SUBSTRATES).join('|')})`),
  preset: f('preset', T.string, 'NAME', "one of the paper's systems (see `presets`); fills the substrate, its params, --waves and --amplitude"),
  ...CATALOGUE_FLAGS,
  'base-substrate': f('base_substrate', T.oneOf(...(catalogue?.laws ?? []).map((l) => l.name)), 'S', `law under the sidewinding contact (default ${catalogue?.defaultBase})`),
  frame: f('frame', T.oneOf('mean', 'head', 'mpc'), 'mean|head|mpc', 'body frame (default mean; mpc = minimum perturbation coordinates)'),
  w1: f('w1', T.real, 'a', 'shape coordinate w1 (sin mode)'),
  w2: f('w2', T.real, 'b', 'shape coordinate w2 (cos mode)'),
  range: f('range', T.positive, 'R', 'grid half-width: w1, w2 in [-R, R]'),
  grid: counted('grid', OPTIONS?.grid_nodes, 'm', 'grid points per axis'),
  amplitude: f('amplitude', T.positive, 'r', 'gait radius r = kappa_m lambda_s'),
  amplitudes: f('amplitudes', RANGES ? T.rangeOf(RANGES.sweep_amplitudes[1]) : T.range, 'a:b:step', `gait radii a, a+step, ..., <= b${RANGES ? ` (${RANGES.sweep_amplitudes.join('..')} values)` : ''}`),
  offset: f('offset', T.real, 'xc', 'gait centre x_c on the w1 axis (default 0)'),
  steps: counted('steps', RANGES?.steps, 'K', 'time steps of the direct RFT integration'),
  bracket: f('bracket', T.boolean, '', 'integrate DA = dA + [A1, A2] instead of dA'),
  rft: f('rft', T.boolean, '', 'also run direct RFT'),
  force: f('force', T.boolean, '', `run even when the work estimate grid^2 x directions x segments exceeds ${OPTIONS?.work_limit.toExponential(1)} (a few minutes of one core); without it such a run is refused`),
  gait: f('gait', T.string, 'FILE|circle:r|offset:r,xc|ellipse:a,b,phi', 'the gait: a file of "w1 w2" lines, or a shape'),
  objective: f('objective', T.oneOf('x', 'y', 'theta'), 'x|y|theta', 'displacement to maximise'),
  order: counted('order', RANGES?.optimize.order, 'K', 'Fourier order of the optimised gait'),
  bound: f('bound', T.positive, 'B', 'shape-space bound of the optimised gait'),
  iterations: counted('iterations', RANGES?.optimize.iterations, 'N', 'optimiser iterations'),
  kind: f('kind', T.oneOf('amplitude', 'offset', 'sidewinding'), 'amplitude|offset|sidewinding', 'which curve'),
  from: f('from', T.real, 'a', 'first abscissa of the curve'),
  to: f('to', T.real, 'b', 'last abscissa of the curve'),
  samples: counted('points', RANGES?.curve_points, 'N', 'points on the curve'),
  'drag-ratios': f('drag_ratios', dragRatios, 'r1,r2,...', 'one curve per viscous drag ratio'),
  format: f(...choices('format'), 'input format (default auto)'),
  points: counted('points', RANGES?.pca.points, 'N', 'resample each midline to N points (default 100)'),
  modes: counted('modes', RANGES?.pca.modes, 'K', 'number of modes to return (at most --points)'),
  'frame-col': f('frame_col', T.string, 'NAME', 'CSV column of the frame index'),
  'point-col': f('point_col', T.string, 'NAME', 'CSV column of the point index'),
  'x-col': f('x_col', T.string, 'NAME', 'CSV column of x'),
  'y-col': f('y_col', T.string, 'NAME', 'CSV column of y'),
  smooth: f('smooth', RANGES ? T.within(...RANGES.pca.smooth) : T.nonneg, 'sigma', `Gaussian smoothing along the body, sigma / L${RANGES ? ` (in [${RANGES.pca.smooth.join(', ')}])` : ''}; 0 interpolates exactly (default: a smoother chosen from the data)`),
  'lambda-s-mode': f(...choices('lambda_s_mode'), 'how lambda_s is found'),
  'lambda-s': f('lambda_s', T.positive, 'L', 'lambda_s in file units (with --lambda-s-mode user)'),
  'min-likelihood': catalogue ? catalogueFlag(catalogue.raw.min_likelihood, 'p') : f('min_likelihood', T.nonneg, 'p', 'DeepLabCut points below this likelihood are missing'),
  fps: f('fps', T.positive, 'Hz', 'frame rate for files without times'),
  nodes: f('nodes', T.names, 'a,b,c', 'midline through these named body parts, in this order (files that name their nodes: DeepLabCut, SLEAP, NWB; default the file\'s order)'),
  'fill-gaps': f('fill_gaps', RANGES ? T.between(...RANGES.pca.fill_gaps) : T.whole, 'K', `fill runs of <= K missing frames by interpolation in time${RANGES ? ` (${RANGES.pca.fill_gaps.join('..')})` : ''}`),
  head: f(...choices('head'), 'which end of the point list is the head'),
  projections: f('include_projections', T.boolean, '', 'add per-trial projections on the modes'),
  projections3: f('include_projections3', T.boolean, '', 'add per-trial projections on 3 modes'),
  cycles: f('include_cycles', T.boolean, '', 'add the gait cycles and their circle fits'),
  template: f('include_template', T.boolean, '', 'add the template summary (mean +- sd over cycles)'),
  density: f('include_density', T.boolean, '', 'add the (w1, w2) probability density'),
  'density-grid': counted('density_grid', RANGES?.pca.density_grid, 'm', 'density grid size (default 40)'),
  covariance: f('include_covariance', T.boolean, '', 'add the covariance matrix of kappa lambda_s'),
  decompose: f('decompose', T.boolean, '', 'error decomposition: linear_curl, linear_total, exp_map, directional, next_order, body_velocity_integral, rft (with direction and vector error)'),
  vary: { ...f('vary', T.string, 'NAME=lo:hi[:k]', 'uncertainty band over a parameter, k values (default 3); repeatable'), repeatable: true },
  units: f('units', T.boolean, '', "also give the displacement per cycle in the preset animal's length unit (mm or cm, Tables S1/S2)"),
  out: f('out', T.string, 'DIR', 'output directory (reproduce: default docs/reproduction)'),
  'export-midlines': f('export_midlines', T.string, 'FILE', 'simulate: write the world-frame midlines to FILE (geophase-midlines/1 JSON)'),
  'num-cycles': counted('cycles', RANGES?.world.cycles, 'K', 'simulate: gait cycles (default 3)'),
  'frames-per-cycle': counted('frames_per_cycle', RANGES?.world.frames_per_cycle, 'F', 'simulate: frames per cycle (default 50)'),
  substeps: counted('substeps', RANGES?.world.substeps, 'k', 'simulate: RK steps between frames (default 4)'),
  heading: f('heading', T.real, 'rad', 'simulate: initial heading of the body (default 0)'),
  noise: f('noise', T.nonneg, 'sd', 'simulate: Gaussian noise on every coordinate, sd in body lengths (default 0)'),
  seed: f('seed', T.whole, 'k', 'simulate: seed of the noise (default 1)'),
  fit: f('fit', T.string, 'PARAM', 'calibrate: the substrate parameter to fit (a catalogue key, e.g. drag_ratio)'),
  'fit-range': f('fit_range', (raw, flag) => {
    const parts = raw.split(':').map((x) => T.real(x, flag));
    if (parts.length !== 2 || !(parts[0] < parts[1])) throw new UsageError(`invalid value for --${flag}: ${shown(raw)} (lo:hi with lo < hi)`);
    return parts;
  }, 'lo:hi', 'calibrate: search range of the parameter (default: the catalogue range)'),
  observed: f('observed', T.real, 'D', 'calibrate: observed forward displacement per cycle, BL (instead of files)'),
  'observed-sd': f('observed_sd', T.nonneg, 's', 'calibrate: its sd, BL (default 0)'),
  'per-file': f('per_file', T.boolean, '', 'observe: one JSON line per file (file, frames, template, observed); refused files as {file, refused}'),
  manifest: f('manifest', T.string, 'FILE', 'observe: also the files listed in FILE (one path per line, or CSV / JSON lines with the path first or as `file`)'),
  shard: f('shard', T.string, 'i/N', 'observe: only every N-th file from the i-th (1-based): the part of job i of an array of N'),
};

/** Checks every given flag of the chosen law (`opts.substrate`; for sidewinding also its base
 *  law) against that law's own range, which may be narrower than the union the flag's parser
 *  checks (--depth is (0, 10] cm on the granular surface); `given`: flag -> raw text. */
export function checkLawRanges(opts, given) {
  const laws = opts.substrate === 'sidewinding'
    ? [SUBSTRATES.sidewinding, SUBSTRATES[opts.base_substrate ?? catalogue?.defaultBase]]
    : [SUBSTRATES[opts.substrate]];
  for (const p of laws.flatMap((s) => s?.params ?? [])) {
    const flag = flagOf(p.key);
    if (given.has(flag)) inCatalogueRange(p)(given.get(flag), flag);
  }
}

export const SUBSTRATE_FLAGS = [...new Set(Object.values(SUBSTRATES).flatMap((s) => s.flags))];
/** The flags every physics command takes. */
export const MODEL = ['substrate', 'preset', ...SUBSTRATE_FLAGS, 'waves', 'segments', 'frame', 'directions'];
/** The parsed catalogue (null without a wasm build). */
export { catalogue };

/** A refusal of the bindings in the user's words: a parameter key the bindings name in
 *  backquotes (`drag_ratio`, `points`, `depth`) becomes the flag of `flags` (a command's flag
 *  list) or `aliases` (key -> flag, for a key the command fills from another flag) that sets it
 *  (--drag-ratio, --samples, --depth), and "invalid parameter --flag" the CLI's own "invalid
 *  value for --flag". */
export function inUserWords(message, flags, aliases = {}) {
  let out = message;
  for (const [key, flag] of Object.entries(aliases)) {
    out = out.split(`invalid parameter \`${key}\``).join(`invalid value for --${flag}`).split(`\`${key}\``).join(`--${flag}`);
  }
  for (const flag of flags) {
    const key = FLAGS[flag]?.key;
    // A key that is another flag's name (`points` of --samples beside --points) stays ambiguous.
    if (!key || (key !== flag && flags.includes(key))) continue;
    out = out.split(`invalid parameter \`${key}\``).join(`invalid value for --${flag}`).split(`\`${key}\``).join(`--${flag}`);
  }
  return out;
}
