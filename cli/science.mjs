// Science options of predict, sweep and curve (bindings/science.rs):
//   --decompose            predict gains decomposition {linear_curl, linear_total, exp_map,
//                          directional, next_order, body_velocity_integral, rft, rft_start_mean
//                          (each dx, dy, dtheta, bl, direction, vector_error, length_error),
//                          cost, family, track}, error_budget, contact and track_angle;
//   --vary NAME=lo:hi[:k]  (repeatable) the result gains band {parameters, values, geometric,
//                          rft}, each of bl, dx and dtheta as {min, median, max}; sweep: per point,
//                          curve: band.points [{x, band}] of the first series.
//   --units                predict and sweep also give `physical` {geometric, rft, unit}: bl per
//                          cycle times the preset animal's body length (Tables S1/S2).
import { plain } from './io.mjs';
import { withPresetAmplitude } from './physics.mjs';

export const SCIENCE_FLAGS = ['decompose', 'vary', 'units'];

/** `{geometric, rft, unit}` in the preset's length unit, or undefined without a body length. */
export function physical(g, p, r) {
  if (p.preset === undefined) return undefined;
  const preset = g.presets().find((x) => x.name === p.preset);
  const L = preset?.body_length;
  if (!L || L.unit === 'BL') return undefined;
  return { geometric: r.geometric.bl * L.value, rft: r.rft.bl * L.value, unit: `${L.unit}/cycle` };
}

function splitFlags(p) {
  const { decompose, vary, units, ...rest } = p;
  return { decompose, vary, units, rest };
}

/** Adds the science keys asked for by `flags` to one predict-like result `out` of `params`. */
function addScience(g, { decompose, vary, units }, params, out) {
  if (units) out.physical = physical(g, params, out) ?? null;
  if (decompose) {
    const { decomposition, error_budget, contact, track_angle } = plain(g.decompose(params));
    Object.assign(out, { decomposition, error_budget, contact, track_angle });
  }
  if (vary) out.band = plain(g.predict_band(params, vary));
  return out;
}

function predictWith(g, run, p) {
  const { rest, ...flags } = splitFlags(p);
  return addScience(g, flags, withPresetAmplitude(g, rest), plain(run(g, rest)));
}

/** Refuses a work estimate `w` (the bindings' `work`) beyond the limit unless `force`, as the
 *  bindings would once they start; returns `w`. */
export function refuseBeyond(w, force) {
  if (w && w.within === false && !force) {
    // The bindings' own wording (analysis/budget.rs), which they give once a run starts.
    const limit = w.limit.toExponential(1).replace('+', '');
    const seconds = Math.round((w.seconds * w.limit) / w.estimate);
    throw new Error(`invalid parameter \`grid\`: ${w.summary}: beyond the limit of ${limit} units (up to ${seconds} s); reduce \`grid\` (or \`directions\`, \`segments\`), or set \`force: true\` (\`--force\` in the CLI) to run it anyway`);
  }
  return w;
}

/** The work of the science keys `flags` ask for on one predict-like `params` (see addScience). */
function checkScience(g, { decompose, vary }, params) {
  if (decompose) refuseBeyond(g.work('decompose', params), params.force);
  if (vary) refuseBeyond(g.work('predict', params, vary), params.force);
}

/** The model of each point of a sweep: its parameters at every amplitude. */
const sweepPoints = ({ amplitudes, ...model }) => amplitudes.map((amplitude) => ({ ...model, amplitude }));

/** predict, sweep and curve with the science flags; other commands unchanged. */
export function withScience(commands) {
  const { predict, sweep, curve } = commands;
  const out = { ...commands };
  out.predict = {
    ...predict,
    synopsis: `${predict.synopsis} [--decompose] [--vary NAME=lo:hi[:k]]... [--units]`,
    flags: [...predict.flags, ...SCIENCE_FLAGS],
    run: (g, p) => predictWith(g, predict.run, p),
    check(g, p) {
      const { rest, ...flags } = splitFlags(p);
      const w = predict.check(g, rest);
      checkScience(g, flags, withPresetAmplitude(g, rest));
      return w;
    },
  };
  out.sweep = {
    ...sweep,
    synopsis: `${sweep.synopsis} [--decompose] [--vary NAME=lo:hi[:k]]... [--units]`,
    flags: [...sweep.flags, ...SCIENCE_FLAGS],
    run(g, p) {
      // The numbers stay those of the one-grid sweep; the science keys are added per point.
      const { rest, ...flags } = splitFlags(p);
      const points = sweepPoints(rest);
      return plain(sweep.run(g, rest)).map((out, i) => addScience(g, flags, points[i], out));
    },
    check(g, p) {
      const { rest, ...flags } = splitFlags(p);
      const w = sweep.check(g, rest);
      for (const point of sweepPoints(rest)) checkScience(g, flags, point);
      return w;
    },
  };
  out.curve = {
    ...curve,
    synopsis: `${curve.synopsis} [--vary NAME=lo:hi[:k]]...`,
    flags: [...curve.flags, 'vary'],
    run(g, p) {
      const { vary, ...rest } = p;
      const result = plain(curve.run(g, rest));
      if (vary) result.band = plain(g.curve_band(rest, vary));
      return result;
    },
    check(g, p) {
      const { vary, ...rest } = p;
      const w = curve.check(g, rest);
      if (vary) refuseBeyond(g.work('curve', rest, vary), rest.force);
      return w;
    },
  };
  return out;
}
