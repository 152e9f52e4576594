// Train split over a pool of module workers (each its own wasm instance, kept
// warm between trainings). The core splits the runs into one block per worker
// (`train_blocks`); each worker trains its block with a Lab as one worker
// trains everything (pace, Pause, Step episode alike) and sends its exact sums
// as bytes (`part`); the engine merges the parts (the core's `Merge`) into the
// curves so far and, once every block has finished, into the result JSON. Runs
// are seeded by (seed, run) and the sums are exact integers, so the result is
// byte-identical for any number of workers. A worker that crashes or is
// terminated is replaced and its block trained again from its start: its part
// is replaced, never added twice, and the merge refuses a result that does not
// cover every run exactly once.

/** Times one block may crash its worker before the training gives up (a panic that repeats). */
const MAX_RETRIES = 3;

/**
 * Least time between two merges (each worker reports about every 100 ms): the page draws the
 * curves once per merge, and its main thread shares the cores with the workers.
 */
const MERGE_MS = 100;

/**
 * @typedef {object} TrainPoolEvents
 * @property {(msg: object) => void} onProgress  the merged `progress` message, as one worker's
 * @property {(msg: object) => void} onFinished  `{ run, json, progress }` of the merged result
 * @property {(msg: object) => void} onConfigError a block's worker refused the config
 * @property {(message: string) => void} onFailed  the training could not go on (the merge failed,
 *                                                 or a block crashed its worker too often)
 */

export class TrainPool {
  /**
   * @param {URL} workerUrl the engine's worker module (the pool's workers run it too)
   * @param {{ request: (msg: object) => Promise<object> }} merger the engine: answers `blocks` and `merge`
   * @param {TrainPoolEvents} events
   */
  constructor(workerUrl, merger, events) {
    this.workerUrl = workerUrl;
    this.merger = merger;
    this.events = events;
    /** @type {{ worker: Worker, job: number|null }[]} */
    this.slots = [];
    /** The current training, or null. */
    this.training = null;
    /** Workers started so far (names them; a test counts restarts). */
    this.started = 0;
    this.crashes = 0;
    /** Blocks trained again after their worker crashed. */
    this.retrained = 0;
    /** Workers lent to a sweep (sweep-pool.js): never stopped while it has them. */
    this.lent = 0;
  }

  /**
   * Lend `n` workers to a sweep (started now if the pool has fewer); a paused training keeps
   * its Labs in them (a scale job goes first in a worker, worker.js). Give them back with
   * `giveBack`.
   */
  lend(n) {
    while (this.slots.length < n) this.slots.push(this.spawn());
    this.lent = n;
    return this.slots.slice(0, n).map((s) => s.worker);
  }

  giveBack() {
    this.lent = 0;
  }

  /** Whether a training is under way (running or paused, not finished). */
  get busy() {
    return Boolean(this.training && !this.training.finished);
  }

  /** Start or stop workers so that `n` are alive (none lent to a sweep is stopped). */
  resize(n) {
    while (this.slots.length < n) this.slots.push(this.spawn());
    while (this.slots.length > Math.max(n, this.lent)) this.slots.pop().worker.terminate();
  }

  spawn() {
    const slot = { worker: null, job: null };
    const worker = new Worker(this.workerUrl, { type: 'module', name: `qsd-train-${this.started++}` });
    worker.addEventListener('message', (e) => { if (slot.worker === worker) this.receive(slot, e.data); });
    worker.addEventListener('error', (e) => {
      e.preventDefault();
      if (slot.worker === worker) this.crash(slot, e.message || 'a training worker stopped unexpectedly');
    });
    slot.worker = worker;
    return slot;
  }

  /** Workers alive now. */
  get size() {
    return this.slots.length;
  }

  /**
   * Train `config` as run `run` on `workers` workers: `mode` 'train' (at `pace`) or 'step'
   * (one episode, then paused). Resolves once the blocks are dispatched.
   */
  async start(config, run, pace, workers, mode = 'train') {
    this.stopJobs();
    this.resize(workers);
    // While a sweep has more workers than asked for, the training still takes only `workers`.
    const size = Math.min(workers, this.slots.length);
    const training = {
      run, config, pace, running: mode === 'train', blocks: null, parts: [], done: [], live: [],
      speeds: [], retries: [], merging: false, dirty: false, finished: false, lastMerge: -Infinity, mergeTimer: 0,
    };
    this.training = training;
    let blocks;
    try {
      ({ blocks } = await this.merger.request({ type: 'blocks', runs: config.runs, workers: size }));
    } catch (e) {
      if (this.training !== training) return;
      this.training = null;
      this.events.onFailed(`the training could not be split: ${e.message}`);
      return;
    }
    if (this.training !== training) return;
    training.blocks = blocks;
    training.parts = blocks.map(() => null);
    training.done = blocks.map(() => false);
    training.retries = blocks.map(() => 0);
    // Paused while the blocks were planned: each starts with the next Train or Step episode.
    blocks.forEach((_, job) => {
      this.slots[job].job = job;
      if (training.running || mode === 'step') this.dispatch(job, training.running ? 'train' : 'step');
    });
  }

  /** Send block `job` to its worker: train it ('train') or one episode of it ('step'). */
  dispatch(job, mode) {
    const t = this.training;
    const slot = this.slots[job];
    slot.job = job;
    const type = mode === 'step' ? 'step-episode' : 'train';
    slot.worker.postMessage({ type, config: t.config, pace: t.pace, run: t.run, block: t.blocks[job], job });
  }

  /** Each unfinished block of the current training, with its worker. */
  *open() {
    const t = this.training;
    if (!t?.blocks) return;
    for (let job = 0; job < t.blocks.length; job++) if (!t.done[job]) yield this.slots[job];
  }

  /** Whether run `run` is the current training and can go on (Train after Pause resumes it). */
  holds(run) {
    return Boolean(this.training && this.training.run === run && !this.training.finished);
  }

  pause() {
    if (!this.training) return;
    this.training.running = false;
    for (const slot of this.open()) slot.worker.postMessage({ type: 'pause' });
  }

  /** Train after Pause: every unfinished block goes on. */
  resume(pace) {
    const t = this.training;
    if (!t) return;
    t.running = true;
    t.pace = pace;
    if (!t.blocks) return; // still planning: start() dispatches with running set
    for (const slot of this.open()) this.dispatch(slot.job, 'train');
  }

  /** Step episode on the current training: one more episode of every unfinished block. */
  step() {
    const t = this.training;
    if (!t) return;
    t.running = false;
    for (const slot of this.open()) this.dispatch(slot.job, 'step');
  }

  pace(pace) {
    if (this.training) this.training.pace = pace;
    for (const slot of this.slots) slot.worker.postMessage({ type: 'pace', pace });
  }

  /** Forget the current training; its workers free their Labs and stay warm. */
  reset() {
    this.training = null;
    for (const slot of this.slots) {
      slot.job = null;
      slot.worker.postMessage({ type: 'reset' });
    }
  }

  stopJobs() {
    if (this.training) this.reset();
  }

  /** Terminate the worker of block `job` (the crash-recovery test's "kill a worker"). */
  kill(job = 0) {
    const slot = this.slots[job];
    if (slot) this.crash(slot, 'terminated');
  }

  receive(slot, msg) {
    const t = this.training;
    switch (msg.type) {
      case 'crashed':
      case 'load-error':
        this.crash(slot, msg.message);
        return;
      case 'config-error':
        if (t && msg.source !== 'sweep' && msg.job === slot.job) {
          this.training = null;
          this.events.onConfigError(msg);
        }
        return;
      case 'progress':
      case 'finished':
        break;
      default:
        return;
    }
    if (!t || msg.run !== t.run || msg.job !== slot.job || !t.blocks) return;
    const job = msg.job;
    t.parts[job] = msg.part;
    if (msg.type === 'progress') {
      if (msg.live?.length) t.live[job] = { live: msg.live, progress: msg.progress };
      t.speeds[job] = msg.steps_per_second;
    } else {
      t.done[job] = true;
    }
    this.merge();
  }

  /** A worker crashed or was terminated: a fresh one in its place trains its block again. */
  crash(slot, message) {
    this.crashes += 1;
    slot.worker.terminate();
    const index = this.slots.indexOf(slot);
    const fresh = this.spawn();
    this.slots[index] = fresh;
    const t = this.training;
    const job = slot.job;
    if (!t?.blocks || job === null || job === undefined || t.done[job]) return;
    t.parts[job] = null;
    t.retries[job] += 1;
    this.retrained += 1;
    if (t.retries[job] > MAX_RETRIES) {
      this.reset();
      this.events.onFailed(`a training worker crashed ${MAX_RETRIES + 1} times on runs ${t.blocks[job][0] + 1}–${t.blocks[job][1]} (${message})`);
      return;
    }
    // Paused: the block starts again with the next Train or Step episode (one episode now
    // would run ahead of the others' after a Step).
    fresh.job = job;
    if (t.running) this.dispatch(job, 'train');
  }

  /** Merge the parts so far (one merge in flight at a time, MERGE_MS apart; the latest parts win). */
  merge() {
    const t = this.training;
    if (t.merging) {
      t.dirty = true;
      return;
    }
    const parts = t.parts.filter((p) => p !== null);
    if (parts.length === 0) return;
    const final = t.done.every(Boolean);
    const wait = t.lastMerge + MERGE_MS - performance.now();
    if (!final && wait > 0) {
      t.mergeTimer ||= setTimeout(() => {
        t.mergeTimer = 0;
        if (this.training === t && !t.finished) this.merge();
      }, wait);
      return;
    }
    clearTimeout(t.mergeTimer);
    t.mergeTimer = 0;
    t.lastMerge = performance.now();
    t.merging = true;
    t.dirty = false;
    this.merger.request({ type: 'merge', config: t.config, parts, final }).then(
      (answer) => {
        t.merging = false;
        if (this.training !== t) return;
        this.publish(answer, final);
        if (t.dirty && !t.finished) this.merge();
      },
      (e) => {
        t.merging = false;
        if (this.training !== t) return;
        this.reset();
        this.events.onFailed(`the parts could not be merged: ${e.message}`);
      },
    );
  }

  /** The merged curves as one worker's `progress` (and `finished` at the end). */
  publish(answer, final) {
    const t = this.training;
    const first = t.live.findIndex((l, job) => l && !t.done[job]);
    const live = (first >= 0 ? t.live[first] : t.live.find(Boolean))?.live ?? new Uint8Array(0);
    const sps = t.speeds.reduce((a, b) => a + (b > 0 ? b : 0), 0);
    const runningNow = t.running && !final;
    this.events.onProgress({
      type: 'progress', run: t.run, progress: answer.progress, curves: answer.curves, stderr: answer.stderr,
      live, liveBlock: first >= 0 ? t.live[first].progress : null, running: runningNow, finished: final,
      steps_per_second: sps, workers: t.blocks.length,
    });
    if (final) {
      t.finished = true;
      this.events.onFinished({ type: 'finished', run: t.run, json: answer.json, progress: answer.progress });
    }
  }
}
