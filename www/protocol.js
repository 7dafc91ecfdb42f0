// The one protocol between the page and its workers (worker.js, every instance the same
// script and method table), and the page's one notion of cancellation.
//
//   page → worker: {wasmModule} first (the page's compiled WebAssembly.Module, so the wasm is
//                  fetched and compiled once for all workers), then {id, method, payload}
//   worker → page: {id, value}                            (typed arrays transferred, no copy)
//                  {id, error: {message, internal, fatal}}
// `internal`: a bug rather than bad input (a message starting "internal error", or a trap);
// `fatal`: the wasm trapped (a Rust panic), so the instance is unusable and the page replaces
// the worker (rpc.js). A call runs to its end in the worker (calls are short: one band of
// rows, one cycle, one curve); cancelling stops waiting for it (`untilAborted`), and the newest
// of a kind of work wins (`newest`).

/** The error a cancelled piece of work rejects with. */
export const cancelledError = () => Object.assign(new Error('cancelled'), { cancelled: true });
export const isCancelled = (e) => Boolean(e?.cancelled);

/** Throws the cancellation once `signal` has aborted. */
export function throwIfAborted(signal) {
  if (signal?.aborted) throw cancelledError();
}

/** `promise`, or the cancellation as soon as `signal` aborts. */
export function untilAborted(promise, signal) {
  if (!signal) return promise;
  if (signal.aborted) return Promise.reject(cancelledError());
  const stopped = new Promise((_, reject) => signal.addEventListener('abort', () => reject(cancelledError()), { once: true }));
  return Promise.race([promise, stopped]);
}

/** Newest-wins work of one kind: `start()` aborts the previous run of the kind and returns
 *  the AbortController of the new one; `abortAll()` aborts every kind. */
export function newest() {
  const runs = new Map();
  return {
    start(kind) {
      runs.get(kind)?.abort();
      const run = new AbortController();
      runs.set(kind, run);
      return run;
    },
    current: (kind, run) => runs.get(kind) === run,
    abortAll: () => runs.forEach((run) => run.abort()),
  };
}

/** The error message as sent: one line. */
const oneLine = (err) => String(err?.message ?? err).replace(/\s*\n\s*/g, ' ');

/** The error shape a worker sends. */
export function errorShape(err) {
  const message = oneLine(err);
  const fatal = err instanceof WebAssembly.RuntimeError;
  return { message, internal: fatal || /^internal error/.test(message), fatal };
}

/** An Error of the page from a worker's error shape (`.internal`, `.fatal`). */
export const errorOf = ({ message, internal, fatal }) => Object.assign(new Error(message), { internal, fatal });

/** The buffers of every typed array in `value`, to transfer rather than copy. */
function transferables(value, list = []) {
  if (ArrayBuffer.isView(value)) list.push(value.buffer);
  else if (Array.isArray(value)) value.forEach((v) => transferables(v, list));
  else if (value && typeof value === 'object') Object.values(value).forEach((v) => transferables(v, list));
  return [...new Set(list)];
}

/** Worker side: answers the page's calls with `methods[method](payload)`, once `init(module)`
 *  (the wasm instance, from the page's module or, without one, loaded by the worker) is ready. */
export function serve(scope, methods, init) {
  let ready = null;
  scope.onmessage = async ({ data }) => {
    if (data?.wasmModule) {
      ready = init(data.wasmModule);
      return;
    }
    const { id, method, payload } = data;
    try {
      await (ready ??= init());
      if (!Object.hasOwn(methods, method)) throw new Error(`internal error: unknown worker method ${method}`);
      const value = await methods[method](payload);
      scope.postMessage({ id, value }, transferables(value));
    } catch (err) {
      scope.postMessage({ id, error: errorShape(err) });
    }
  };
}
