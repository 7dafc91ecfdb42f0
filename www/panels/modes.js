// Eigenmodes panel: PCA numbers as text and the plot of the curvature modes (drawn by Rust).
import { fitCanvas } from '../canvas.js';
import { fmt } from '../format.js';
import { $, setNumber, setText } from '../dom.js';

const canvas = () => $('modes-canvas');

export function showPcaNumbers(pca) {
  setNumber('frames-total', pca.frames_total);
  setNumber('frames-used', pca.frames_used);
  setNumber('frames-skipped', pca.frames_skipped);
  setNumber('points-dropped', pca.points_dropped_low_likelihood ?? 0);
  setNumber('points', pca.points);
  setNumber('body-length', pca.body_length);
  setNumber('lambda-s', pca.lambda_s);
  const body = $('variance-body');
  body.replaceChildren();
  let cumulative = 0;
  const shown = Math.max(pca.modes?.length ?? 0, Math.min(4, pca.variance_fraction.length));
  pca.variance_fraction.slice(0, shown).forEach((v, i) => {
    cumulative += v;
    const fit = pca.fit?.[i];
    const tr = document.createElement('tr');
    const cell = (text, id, value) => {
      const td = document.createElement('td');
      td.textContent = text;
      if (id) { td.id = id; td.dataset.testid = id; td.dataset.value = String(value); }
      tr.append(td);
    };
    const th = document.createElement('th');
    th.textContent = String(i + 1);
    tr.append(th);
    cell(`${fmt(100 * v, 3)} %`, `variance-${i + 1}`, v);
    cell(`${fmt(100 * cumulative, 3)} %`, `cumulative-${i + 1}`, cumulative);
    cell(fit ? fmt(fit.waves, 3) : '–', `fit-waves-${i + 1}`, fit?.waves);
    cell(fit ? fmt(fit.phase, 3) : '–');
    cell(fit ? fmt(fit.r2, 3) : '–', `fit-r2-${i + 1}`, fit?.r2);
    body.append(tr);
  });
  setText('points', String(pca.points));
  setText('read-as', readAs(pca.sources));
}

/** What each file was read as: format, length unit, frame rate and nodes, as the reader found them. */
function readAs(sources) {
  if (!sources?.length) return '–';
  return sources.map((s) => {
    const fps = s.fps ? `${fmt(s.fps, 4)} Hz` : 'no frame rate';
    const nodes = s.nodes?.length ? `; nodes ${s.nodes.join(', ')}` : '';
    return `${s.file}: ${s.format}, ${s.units ?? 'unit not stated'}, ${fps}${nodes}`;
  }).join(' | ');
}

export function drawModes(gp, pca) {
  fitCanvas(canvas());
  gp.plot_modes(canvas(), pca);
}
