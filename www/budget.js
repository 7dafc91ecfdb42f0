// The work budget on the page: before a connection grid is sampled, the bindings'
// `work(command, params, vary)` (crate/src/bindings/work.rs, crate/src/analysis/budget.rs)
// estimates grid² × directions × segments; beyond the limit the page asks first, for the main
// analysis and for every worker-run panel (optimiser, curves, decomposition, band) alike. An
// answer holds for that panel and that amount of work (grids, grid, directions, segments)
// until the page is reloaded, so moving the gait on an agreed grid does not ask again.
//
// createBudget(deps) is called once by main.js; deps: gp (the bindings), ask(question) (true
// to run; default window.confirm).

/** Worker calls that sample a connection grid: the `work` command of their payload. */
const SAMPLING = {
  height: (p) => ['height', p],
  decompose: (p) => ['decompose', p],
  curve: (p) => ['curve', p],
  optimize: (p) => ['optimize', p],
  curve_band: ({ params, vary }) => ['curve', params, vary],
};

export function createBudget({ gp, ask = (question) => window.confirm(question) }) {
  const agreed = new Set(); // the answers given this visit, by panel and amount of work

  /** `params` ready for `command` (a name `work` knows; with `vary`, its band): unchanged
   *  within the budget; with `force: true` when the user agrees to a run beyond it; a refusal
   *  ("not started: …", an Error with `declined` set, for the status area) when they decline.
   *  `who` names the panel in the question. */
  function withinBudget(command, params, { vary, who = 'analysis' } = {}) {
    const w = gp.work(command, params, vary);
    if (w.within) return params;
    const key = JSON.stringify([who, w.grids, w.grid, w.directions, w.segments]);
    if (!agreed.has(key)) {
      const limit = w.limit.toExponential(1);
      if (!ask(`The ${who} needs ${w.summary}, beyond the limit of ${limit}. Run it anyway?`)) {
        throw Object.assign(new Error(`not started: ${w.summary}, beyond the limit of ${limit}; reduce the grid`), { declined: true });
      }
      agreed.add(key);
    }
    return { ...params, force: true };
  }

  /** The payload of worker call `type` ready to send, asked first by `withinBudget` when the
   *  call samples a grid (others pass unchanged); `who` names the panel. */
  function budgeted(type, payload, who) {
    if (!Object.hasOwn(SAMPLING, type)) return payload;
    const [command, params, vary] = SAMPLING[type](payload);
    const ready = withinBudget(command, params, { vary, who });
    return type === 'curve_band' ? { ...payload, params: ready } : ready;
  }

  return { withinBudget, budgeted };
}
