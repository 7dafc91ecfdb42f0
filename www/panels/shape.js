// Shape-space panel: variance explained as bars, the covariance matrix of κλ_s,
// and the (w1, w2) density of the loaded data with each trial's trajectory and the template
// circle, from one `pca` run with include_density, include_projections and
// include_covariance (drawn by Rust).
import { fitCanvas } from '../canvas.js';
import { fmt } from '../format.js';
import { $, setNumber } from '../dom.js';

export const PCA_EXTRAS = { include_template: true, include_density: true, include_projections: true, include_covariance: true };
export const PLOTS = ['variance', 'covariance', 'density'];
const FN = { variance: 'plot_variance', covariance: 'plot_covariance', density: 'plot_density' };

export const canvas = (name) => $(`${name}-canvas`);

export function drawShape(gp, pca, name) {
  fitCanvas(canvas(name));
  gp[FN[name]](canvas(name), pca);
}

export function svgShape(gp, pca, name, width, height) {
  return gp[FN[name]]({ width, height }, pca);
}

export function showShapeNumbers(pca) {
  setNumber('shape-mode1', pca.variance_fraction[0]);
  setNumber('shape-mode2', pca.variance_fraction[1] ?? NaN);
  const t = pca.template;
  setNumber('shape-radius', t ? t.radius.mean : NaN);
  $('shape-radius').textContent = t ? `${fmt(t.radius.mean, 3)} ± ${fmt(t.radius.sd, 2)}` : 'no full cycle';
}

/** CSV tables of the shape-space results. */
export function shapeCsv(pca, name) {
  if (name === 'variance') {
    let c = 0;
    return { header: ['mode', 'variance_fraction', 'cumulative'], rows: pca.variance_fraction.map((v, i) => [i + 1, v, (c += v)]) };
  }
  if (name === 'covariance') {
    const n = pca.covariance.length;
    return { header: ['i', ...Array.from({ length: n }, (_, j) => `c${j}`)], rows: pca.covariance.map((r, i) => [i, ...r]) };
  }
  const d = pca.density;
  const rows = [];
  d.w1.forEach((a, i) => d.w2.forEach((b, j) => rows.push([a, b, d.density[i][j]])));
  return { header: ['w1', 'w2', 'density'], rows };
}
