// CLI commands of the geometry bindings: gait-integral, curve, optimize.
import { readInput } from './io.mjs';
import { MODEL } from './flags.mjs';
import { withPresetAmplitude } from './physics.mjs';

const SHAPES = /^(circle|offset|ellipse):/;

/** The binding's parameters: a shape as given, a FILE read into `gait_file`. */
function gaitParams(g, p) {
  if (SHAPES.test(p.gait)) return p;
  const { gait, ...rest } = p;
  return { ...rest, gait_file: readInput('gait', gait, g.reader_limits().whole) };
}

export const GEOMETRY = {
  'gait-integral': {
    synopsis: 'gait-integral --substrate S|--preset P [params] --gait FILE|circle:r|offset:r,xc|ellipse:a,b,phi [--grid m] [--range R] [--rft] [--steps K] [--frame mean|head|mpc] [--force]',
    about: 'integrals over any closed gait: area, orientation, curl (dA), total (DA), line (the Stokes cross-check), exp_map, rft (with --rft); a FILE has one "w1 w2" pair per line',
    flags: [...MODEL, 'gait', 'grid', 'range', 'rft', 'steps', 'force'],
    required: ['substrate|preset', 'gait'],
    run: (g, p) => g.gait_integral(gaitParams(g, p)),
    check: (g, p) => g.work('gait_integral', gaitParams(g, p)),
  },
  curve: {
    synopsis: 'curve --substrate S|--preset P [params] --kind amplitude|offset|sidewinding [--from a] [--to b] [--samples N] [--amplitude r] [--drag-ratios r1,r2] [--grid m] [--bracket] [--rft] [--steps K] [--frame mean|head|mpc] [--force]',
    about: 'performance curves: displacement vs kappa_m lambda_s (amplitude), rotation per cycle vs offset x_c (offset), sqrt(dx^2+dy^2) (sidewinding); series per drag ratio with the optimum',
    flags: [...MODEL, 'kind', 'from', 'to', 'samples', 'amplitude', 'drag-ratios', 'grid', 'bracket', 'rft', 'steps', 'force'],
    required: ['substrate|preset', 'kind'],
    run: (g, p) => g.curve(p),
    check: (g, p) => g.work('curve', p),
  },
  optimize: {
    synopsis: 'optimize --substrate S|--preset P [params] --objective x|y|theta [--order K] [--bound B] [--amplitude r] [--offset xc] [--bracket] [--grid m] [--iterations N] [--steps K] [--frame mean|head|mpc] [--force]',
    about: 'the Fourier gait (order <= 4) maximising displacement per cycle within the bound, its direct-RFT check, the best centred circle, and the distance of the animal circle (--amplitude, --offset) from it',
    flags: [...MODEL, 'objective', 'order', 'bound', 'amplitude', 'offset', 'bracket', 'grid', 'iterations', 'steps', 'force'],
    required: ['substrate|preset', 'objective'],
    run: (g, p) => g.optimize(withPresetAmplitude(g, p)),
    check: (g, p) => g.work('optimize', withPresetAmplitude(g, p)),
  },
};
