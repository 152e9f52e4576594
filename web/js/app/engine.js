// The page's handle on the training worker: starts it, forwards messages,
// turns request/response pairs into promises, and restarts the worker after
// a crash (a wasm panic, an uncaught error, a failed load) so the page can
// carry on with everything it had.

/**
 * @typedef {object} EngineEvents
 * @property {(msg: object) => void} onMessage   every message from the worker
 * @property {(info: { message: string, loaded: boolean, willRestart: boolean }) => void} onCrash
 * @property {() => void} onRestart             a new worker is starting
 */

const MAX_LOAD_FAILURES = 3;

export class Engine {
  /**
   * @param {URL} url the module worker's URL
   * @param {EngineEvents} events
   */
  constructor(url, events) {
    this.url = url;
    this.events = events;
    this.worker = null;
    this.ready = false;
    this.loadFailures = 0;
    this.nextId = 1;
    /** @type {Map<number, { resolve: Function, reject: Function }>} */
    this.pending = new Map();
    this.start();
  }

  /** Start a fresh worker. */
  start() {
    this.ready = false;
    const worker = new Worker(this.url, { type: 'module', name: 'qsd-engine' });
    worker.addEventListener('message', (e) => this.receive(worker, e.data));
    // An uncaught error in the worker, or a module that failed to load.
    worker.addEventListener('error', (e) => {
      e.preventDefault();
      this.crash(worker, e.message || 'the training engine stopped unexpectedly (or its module failed to load)');
    });
    worker.addEventListener('messageerror', () => this.crash(worker, 'a message from the training engine could not be read'));
    this.worker = worker;
  }

  receive(worker, msg) {
    if (worker !== this.worker) return; // a message from a worker already replaced
    if (msg.type === 'ready') {
      this.ready = true;
      this.loadFailures = 0;
    }
    if (msg.type === 'crashed') {
      this.crash(worker, msg.message);
      return;
    }
    if (msg.type === 'load-error') {
      this.crash(worker, `the wasm core failed to load: ${msg.message}`);
      return;
    }
    if (msg.id !== undefined && this.pending.has(msg.id)) {
      const { resolve, reject } = this.pending.get(msg.id);
      this.pending.delete(msg.id);
      // A refusal keeps the core's typed parts (kind, field, allowed, got, reason) on the Error.
      if (msg.type === 'error') reject(Object.assign(new Error(msg.message), msg.error ?? {}));
      else resolve(msg);
      return;
    }
    this.events.onMessage(msg);
  }

  crash(worker, message) {
    if (worker !== this.worker) return;
    const loaded = this.ready;
    worker.terminate();
    this.worker = null;
    // `restarted` tells a caller its request was lost with the worker, not refused by it.
    const lost = Object.assign(new Error(`training engine restarted: ${message}`), { restarted: true });
    for (const { reject } of this.pending.values()) reject(lost);
    this.pending.clear();
    if (!loaded) this.loadFailures += 1;
    // A worker that never loaded is retried a few times with a growing delay
    // (e.g. the wasm is still being built), then left alone.
    const willRestart = loaded || this.loadFailures < MAX_LOAD_FAILURES;
    this.events.onCrash({ message, loaded, willRestart });
    if (willRestart) {
      setTimeout(() => {
        this.start();
        this.events.onRestart();
      }, loaded ? 0 : 500 * this.loadFailures);
    }
  }

  /** Post a fire-and-forget message. */
  post(msg) {
    if (this.worker) this.worker.postMessage(msg);
  }

  /**
   * Post a message that the worker answers (it echoes `id`).
   * @returns {Promise<object>} the answer, rejected on an error or a restart
   */
  request(msg) {
    if (!this.worker) return Promise.reject(new Error('the training engine is not running'));
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject });
      this.worker.postMessage({ ...msg, id });
    });
  }

  /** Retry after giving up on a worker that would not load. */
  retry() {
    if (this.worker) return;
    this.loadFailures = 0;
    this.start();
    this.events.onRestart();
  }
}
