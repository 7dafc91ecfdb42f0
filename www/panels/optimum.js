// Optimiser panel: the optimal Fourier gait over the height function of the
// chosen component, its value against the best centred circle and the animal's gait
// (`optimize` export), optionally with the connection as a quiver (drawn by Rust).
import { fitCanvas } from '../canvas.js';
import { $, setNumber } from '../dom.js';

export const canvas = () => $('optimum-canvas');

export function drawOptimum(gp, height, opt, gait, options) {
  fitCanvas(canvas());
  gp.plot_optimum(canvas(), height, opt, gait, options);
}

export function showOptimumNumbers(opt) {
  setNumber('optimum-value', opt.optimum.value);
  setNumber('optimum-rft', opt.optimum_rft[opt.objective === 'theta' ? 'dtheta' : `d${opt.objective}`]);
  setNumber('optimum-circle', opt.best_circle.value);
  setNumber('optimum-circle-amplitude', opt.best_circle.amplitude);
  setNumber('optimum-animal', opt.animal_value);
  setNumber('optimum-fraction', opt.animal_fraction);
  setNumber('optimum-distance', opt.distance_rms);
}

export function optimumCsv(opt) {
  return {
    header: ['k', 'w1', 'w2'],
    rows: opt.path.map((p, k) => [k, p[0], p[1]]),
    meta: {
      objective: opt.objective, optimum_value: opt.optimum.value, best_circle: opt.best_circle,
      animal_value: opt.animal_value, animal_fraction: opt.animal_fraction, distance_rms: opt.distance_rms,
      distance_hausdorff: opt.distance_hausdorff, iterations: opt.iterations, optimum_rft: opt.optimum_rft,
    },
  };
}
