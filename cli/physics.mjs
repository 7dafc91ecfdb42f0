// CLI commands of the physics bindings: presets, connection, height, predict, sweep.
import { nestFields } from './io.mjs';
import { MODEL } from './flags.mjs';
import { UsageError } from './types.mjs';

/** Fills --amplitude from the preset (the animal's measured kappa_m lambda_s) when omitted. */
export function withPresetAmplitude(g, p, key = 'amplitude') {
  if (p.preset === undefined || p[key] !== undefined) return p;
  const preset = g.presets().find((x) => x.name === p.preset);
  if (!preset) throw new UsageError(`unknown preset ${JSON.stringify(p.preset)} (see \`presets\`)`);
  return { ...p, [key]: preset.amplitude };
}

export const PHYSICS = {
  substrates: {
    synopsis: 'substrates',
    about: 'the substrate catalogue: every law with its parameters (key, unit, default, range, description, source), the body parameters and the mu shorthand',
    flags: [],
    required: [],
    run: (g) => g.substrates(),
    check: (g) => g.substrates(),
  },
  presets: {
    synopsis: 'presets   (also: --list-presets)',
    about: "the paper's systems (Tables S1/S2): name, description, params, waves, amplitude, displacement, displacement_sd, source",
    flags: [],
    required: [],
    run: (g) => g.presets(),
    check: (g) => g.presets(),
  },
  connection: {
    synopsis: 'connection --substrate S|--preset P [params] [--waves n] --w1 a --w2 b [--segments 100] [--directions K] [--frame mean|head]',
    about: 'local connection A at shape (w1, w2): A (3 rows x, y, theta x 2 columns), residual (linearity ansatz), solver',
    flags: [...MODEL, 'w1', 'w2'],
    required: ['substrate|preset', 'w1', 'w2'],
    run: (g, p) => g.connection(p),
    check: (g, p) => g.work('connection', p),
  },
  height: {
    synopsis: 'height --substrate S|--preset P [params] [--waves n] --range R --grid m [--segments N] [--frame mean|head|mpc] [--force]',
    about: 'height functions on an m x m grid: m, w1, w2 (axes), x, y, theta (dA, m x m, row index = w1), total (DA = dA + [A1,A2]), connection, residual, beta (mpc only), solver, masked_nodes and ambiguous_nodes ([[w1, w2], ...]: failed solves, NaN in connection; a second force-balance solution)',
    flags: [...MODEL, 'range', 'grid', 'force'],
    required: ['substrate|preset', 'range', 'grid'],
    run(g, p) {
      const h = g.height(p);
      return nestFields(h, h.m);
    },
    check: (g, p) => g.work('height', p),
  },
  predict: {
    synopsis: 'predict --substrate S|--preset P [params] [--waves n] --amplitude r [--offset xc] [--grid m] [--range R] [--segments N] [--steps K] [--frame mean|head|mpc] [--bracket] [--force]',
    about: 'displacement per cycle of the circular gait: amplitude, offset, geometric and rft {dx, dy, dtheta, bl}, exp_map, frame, solver {solves, failures}, masked_nodes, ambiguous_nodes (as for height)',
    flags: [...MODEL, 'amplitude', 'offset', 'grid', 'range', 'steps', 'bracket', 'force'],
    required: ['substrate|preset', 'amplitude|preset'],
    run: (g, p) => g.predict(withPresetAmplitude(g, p)),
    check: (g, p) => g.work('predict', withPresetAmplitude(g, p)),
  },
  sweep: {
    synopsis: 'sweep --substrate S|--preset P [params] [--waves n] --amplitudes a:b:step [--offset xc] [--grid m] [--range R] [--segments N] [--steps K] [--frame mean|head|mpc] [--bracket] [--force]',
    about: 'a JSON array with one predict result per amplitude a, a+step, ..., <= b, all on one grid (the page\'s performance curve)',
    flags: [...MODEL, 'amplitudes', 'offset', 'grid', 'range', 'steps', 'bracket', 'force'],
    required: ['substrate|preset', 'amplitudes'],
    run: (g, p) => g.sweep(p).points,
    check: (g, p) => g.work('sweep', p),
  },
};
