// Main-thread client of worker.js: call(type, payload) -> Promise of the value.
// Errors reject with an Error carrying `.internal`. If the wasm traps, the
// worker is replaced, so later calls still work. Every worker gets the page's compiled
// WebAssembly.Module as its first message ({wasmModule}), so the wasm is fetched and compiled
// once for the page and all its workers (a worker without one loads it itself).

let wasmModule = null;
/** The compiled module handed to every worker started from now on. */
export function shareWasmModule(module) {
  wasmModule = module;
}

export class Compute {
  constructor(url = new URL('./worker.js', import.meta.url)) {
    this.url = url;
    this.nextId = 1;
    this.pending = new Map();
    this.start();
  }

  start() {
    this.worker = new Worker(this.url, { type: 'module' });
    if (wasmModule) this.worker.postMessage({ wasmModule });
    this.worker.onmessage = (e) => this.receive(e.data);
    this.worker.onerror = (e) => {
      // The worker script itself failed (load error, syntax error): fail everything pending.
      e.preventDefault();
      this.failAll(`internal error: compute worker failed: ${e.message || 'could not load worker.js or the wasm'}`);
    };
    this.worker.onmessageerror = () => this.failAll('internal error: a worker message could not be decoded');
  }

  failAll(message) {
    for (const p of this.pending.values()) p.reject(Object.assign(new Error(message), { internal: true }));
    this.pending.clear();
  }

  receive(msg) {
    const p = this.pending.get(msg.id);
    if (!p) return;
    this.pending.delete(msg.id);
    if (msg.type === 'result') p.resolve(msg.value);
    else {
      p.reject(Object.assign(new Error(msg.message), { internal: msg.internal }));
      if (msg.fatal) this.restart();
    }
  }

  restart() {
    this.worker.terminate();
    this.failAll('internal error: the compute worker crashed and was restarted');
    this.start();
  }

  /** Returns a promise of the value (`.id` is the call's id). */
  call(type, payload) {
    const id = this.nextId++;
    const promise = new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject });
      this.worker.postMessage({ id, type, payload });
    });
    promise.id = id;
    return promise;
  }
}
