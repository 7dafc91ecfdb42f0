// Curves panel: rotation per cycle against the gait offset (turning, Fig. 6E)
// and √(Δx² + Δy²) against κmλs (sidewinding, Figs. 9–10), each geometric (line) and direct
// RFT (markers), from the `curve` export; drawn by Rust.
import { fitCanvas } from '../canvas.js';
import { $, setNumber } from '../dom.js';

export const PLOTS = ['turning', 'sidewinding'];
export const canvas = (name) => $(`${name}-canvas`);

/** `curve` parameters of `name` for the model and gait (offsets inside the circle). */
export function curveParams(name, model, gait, grid) {
  if (name === 'turning') {
    const lim = 0.8 * gait.amplitude;
    return { ...model, kind: 'offset', amplitude: gait.amplitude, from: -lim, to: lim, points: 9, grid, rft: true };
  }
  return { ...model, kind: 'sidewinding', from: 1, to: 10, points: 10, grid, rft: true };
}

export function drawCurve(gp, curve, name) {
  fitCanvas(canvas(name));
  gp.plot_curve(canvas(name), curve);
}

export function showCurveNumbers(curve, name) {
  const s = curve.series[0];
  setNumber(`${name}-solver`, s.solver?.failures ?? 0);
  $(`${name}-solver`).textContent = s.solver ? `${s.solver.solves} solves, ${s.solver.failures} failures` : '–';
}

export function curveCsv(curve) {
  const rows = [];
  for (const s of curve.series) {
    for (const p of s.points) {
      const g = p.geometric;
      const r = p.rft ?? {};
      rows.push([s.drag_ratio ?? '', p.x, g.dx, g.dy, g.dtheta, g.bl, r.dx ?? '', r.dy ?? '', r.dtheta ?? '', r.bl ?? '']);
    }
  }
  return {
    header: ['drag_ratio', 'x', 'geometric_dx', 'geometric_dy', 'geometric_dtheta', 'geometric_bl', 'rft_dx', 'rft_dy', 'rft_dtheta', 'rft_bl'],
    rows,
    meta: { kind: curve.kind, solver: curve.series.map((s) => s.solver) },
  };
}
