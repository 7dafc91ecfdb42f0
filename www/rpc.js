// Main-thread client of one worker (worker.js; protocol.js): call(method, payload, signal)
// → Promise of the value. Errors reject with an Error carrying `.internal`; an aborted
// `signal` rejects with the cancellation. If the wasm traps, the worker is replaced, so later
// calls still work. Every worker gets the page's compiled WebAssembly.Module (`wasmModule`) as
// its first message, so the wasm is fetched and compiled once for the page and all its workers.
import { errorOf, untilAborted } from './protocol.js';

const WORKER = new URL('./worker.js', import.meta.url);

export class Compute {
  /** `name` says which worker in the errors ("compute", "pool", "view"). */
  constructor(wasmModule, name = 'compute') {
    this.wasmModule = wasmModule;
    this.name = name;
    this.nextId = 1;
    this.pending = new Map();
    this.start();
  }

  start() {
    this.worker = new Worker(WORKER, { type: 'module' });
    if (this.wasmModule) this.worker.postMessage({ wasmModule: this.wasmModule });
    this.worker.onmessage = (e) => this.receive(e.data);
    this.worker.onerror = (e) => {
      // The worker script itself failed (load error, syntax error): fail everything pending.
      e.preventDefault();
      this.failAll(`internal error: ${this.name} worker failed: ${e.message || 'could not load worker.js or the wasm'}`);
    };
    this.worker.onmessageerror = () => this.failAll('internal error: a worker message could not be decoded');
  }

  failAll(message) {
    for (const p of this.pending.values()) p.reject(errorOf({ message, internal: true }));
    this.pending.clear();
  }

  receive({ id, value, error }) {
    const p = this.pending.get(id);
    if (!p) return;
    this.pending.delete(id);
    if (!error) return p.resolve(value);
    p.reject(errorOf(error));
    if (error.fatal) this.restart();
  }

  restart() {
    this.worker.terminate();
    this.failAll(`internal error: the ${this.name} worker crashed and was restarted`);
    this.start();
  }

  /** A promise of the value of `method(payload)` in the worker; rejects `.cancelled` once
   *  `signal` aborts (the call itself runs to its end). */
  call(method, payload, signal) {
    const id = this.nextId++;
    const promise = new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject });
      this.worker.postMessage({ id, method, payload });
    });
    return untilAborted(promise, signal);
  }
}
