// The parallel sweep: several module workers (each with its own wasm
// instance; Train's pool lends them, train-pool.js, so they are started once
// and warm) train whole scale factors, one Lab per scale, and hand back their
// `result_json()` texts. The core's runs are seeded per (seed, run), so a
// scale trained alone gives exactly the result it has inside a sequential
// sweep; `assemble_sweep` then builds the sweep JSON the CLI prints.

/** Most workers a sweep uses: more rarely helps and costs memory per wasm instance. */
export const MAX_SWEEP_WORKERS = 4;

/**
 * How many workers a sweep of `scaleCount` scales uses: the machine's cores,
 * at least 1, at most the number of scales and MAX_SWEEP_WORKERS.
 * @param {number} scaleCount
 * @param {number} [cores] navigator.hardwareConcurrency
 */
export function sweepWorkerCount(scaleCount, cores = navigator.hardwareConcurrency) {
  const c = Number.isFinite(cores) && cores >= 1 ? Math.floor(cores) : 1;
  return Math.max(1, Math.min(c, scaleCount, MAX_SWEEP_WORKERS));
}

/**
 * @typedef {object} PoolEvents
 * @property {(fraction: number, doneCount: number) => void} onProgress  overall share done (0..1)
 * @property {(reports: string[]) => void} onDone   result_json() per scale, in sweep order
 * @property {(message: string) => void} onError    a worker failed; the pool has stopped
 */

export class SweepPool {
  /**
   * Start training `scales` with `config` (its `scale` is replaced per job).
   * @param {{ lend: (n: number) => Worker[], giveBack: () => void }} lender Train's pool
   * @param {object} config base config
   * @param {number[]} scales
   * @param {number} workerCount
   * @param {PoolEvents} events
   */
  constructor(lender, config, scales, workerCount, events) {
    this.config = config;
    this.scales = scales;
    this.events = events;
    this.reports = new Array(scales.length).fill(null);
    this.fractions = new Array(scales.length).fill(0);
    this.next = 0;
    this.stopped = false;
    this.lender = lender;
    this.workers = [];
    /** Each worker's listeners, removed when the sweep gives it back. */
    this.listeners = [];
    for (const worker of lender.lend(workerCount)) {
      const onMessage = (e) => this.receive(worker, e.data);
      const onError = (e) => {
        e.preventDefault();
        this.fail(e.message || 'a sweep worker stopped unexpectedly');
      };
      worker.addEventListener('message', onMessage);
      worker.addEventListener('error', onError);
      this.listeners.push([worker, onMessage, onError]);
      this.workers.push(worker);
      this.dispatch(worker);
    }
  }

  /** Give a worker the next untrained scale, if any. */
  dispatch(worker) {
    if (this.stopped || this.next >= this.scales.length) return;
    const index = this.next++;
    worker.postMessage({ type: 'scale-job', job: index, config: { ...this.config, scale: this.scales[index] } });
  }

  receive(worker, msg) {
    if (this.stopped) return;
    switch (msg.type) {
      case 'job-progress':
        this.fractions[msg.job] = msg.fraction;
        this.report();
        break;
      case 'job-done':
        this.reports[msg.job] = msg.json;
        this.fractions[msg.job] = 1;
        this.report();
        if (this.reports.every((r) => r !== null)) {
          this.stop();
          this.events.onDone(this.reports);
        } else {
          this.dispatch(worker);
        }
        break;
      case 'config-error':
        if (msg.source === 'sweep') this.fail(msg.message);
        break;
      case 'load-error':
      case 'crashed':
      case 'error':
        this.fail(msg.message);
        break;
      default:
        break;
    }
  }

  report() {
    const done = this.reports.filter((r) => r !== null).length;
    const sum = this.fractions.reduce((a, b) => a + b, 0);
    this.events.onProgress(sum / this.scales.length, done);
  }

  fail(message) {
    if (this.stopped) return;
    this.stop();
    this.events.onError(message);
  }

  /** Stop every worker's job at once (Cancel, or the end of the sweep) and give the workers back, warm. */
  stop() {
    if (this.stopped) return;
    this.stopped = true;
    for (const [worker, onMessage, onError] of this.listeners) {
      worker.removeEventListener('message', onMessage);
      worker.removeEventListener('error', onError);
      worker.postMessage({ type: 'cancel-job' });
    }
    this.listeners = [];
    this.workers = [];
    this.lender.giveBack();
  }
}
