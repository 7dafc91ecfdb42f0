// CLI commands of the kinematics bindings: pca.
import { readerOf } from './io.mjs';
import { UsageError } from './types.mjs';

const PCA_FLAGS = ['format', 'points', 'modes', 'frame-col', 'point-col', 'x-col', 'y-col', 'smooth',
  'lambda-s-mode', 'lambda-s', 'min-likelihood', 'fps', 'nodes', 'fill-gaps', 'head', 'projections', 'projections3',
  'cycles', 'template', 'density', 'density-grid', 'covariance'];

export const KINEMATICS = {
  pca: {
    synopsis: 'pca FILE... [--format auto|csv|wcon|dlc|json] [--points N] [--modes K] [--frame-col C] [--point-col C] [--x-col C] [--y-col C] [--min-likelihood p] [--fps Hz] [--nodes a,b,c] [--fill-gaps K] [--smooth s] [--head first|last|auto] [--lambda-s-mode M] [--lambda-s L] [--projections] [--projections3] [--cycles] [--template] [--density] [--density-grid m] [--covariance]',
    about: 'curvature PCA of midline files (trials of one species): frames_total, frames_used, frames_skipped, points, body_length, lambda_s, variance_fraction, modes, fit, warnings (plausibility of the data), sources (format, units, fps, nodes read from each file), and with flags projections, cycles, template, density, covariance',
    positional: 'FILE',
    flags: PCA_FLAGS,
    required: [],
    run(g, opts, files) {
      if (files.length === 0) throw new UsageError('pca needs at least one FILE');
      return readerOf(g, opts, files).report();
    },
  },
};
