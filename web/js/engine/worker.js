// The training engine: a module worker that owns the wasm core, so the page's
// main thread never trains and stays responsive.
//
// Messages are small tagged objects `{ type: '...' }`, dispatched by one
// `switch` (the style of wasm-bindgen's without-a-bundler example). Training
// runs in slices of ~16 ms (`advance(budget)`), yielding between slices so a
// Pause, Reset or new configuration takes effect within a slice or two. The
// page gets a progress report (curves as transferred Float64Arrays plus the
// latest live episode) about every 100 ms, never one message per step.
//
// Protocol (page → worker):
//   { type: 'geometry', rows, cols }         → { type: 'geometry', rows, cols, table, poses }
//   { type: 'resolve', id, pairs }           → { type: 'resolved', id, config, problems }  the core's rule on [[key, text], …]
//   { type: 'switch-preset', id, config, preset } → { type: 'switched', id, config, error }  the core's preset switch
//   { type: 'validate', id, config }         → { type: 'validated', id, error, warnings, optimumKey }  (error: a typed error or
//                                            null; warnings: the core's [{field, message}] for a valid config)
//   { type: 'compare', id, a, b }            → { type: 'compared', id, effect, error }  compare_effect of two
//                                            result_json texts (B against the pinned A)
//   { type: 'plan-sweep', id, config, scales } → { type: 'planned', id, scales, error }  (scales text; error typed or null)
//   { type: 'play', id, config, cells }      → { type: 'played', id, played, error }  Be the arm: cells scored (error typed)
//   { type: 'spread', id, config, run, episode } → { type: 'spread', id, spread, error }  Learning spreads:
//                                            run `run` after `episode` episodes (learning_spread; error typed)
//   { type: 'train', config, pace, run, block?, job? } start (or resume, if the same config is paused);
//                                            `run` is the page's id, echoed in progress/finished; a pool
//                                            worker of a split Train (train-pool.js) gets `block`
//                                            [start, end] (Lab.block) and `job`, echoed with its `part`
//   { type: 'pause' } / { type: 'resume' }
//   { type: 'step-episode', config, run, block?, job? } exactly one episode round (advance(1)), then paused
//   { type: 'pace', pace }                   'max' or episode rounds per second ('20', '5', '1')
//   { type: 'reset' }                        → { type: 'reset-done' }
//   { type: 'optimum', id, config }          → { type: 'optimum', id, optimum }  (or error: typed)
//   { type: 'assemble', id, config, reports: result_json texts } → { type: 'assembled', id, json }  (assemble_sweep, on the parsed texts)
//   { type: 'blocks', id, runs, workers }   → { type: 'blocks', id, blocks: [[start, end], …] }  a split Train's
//                                            blocks (train_blocks)
//   { type: 'merge', id, config, parts, final } → { type: 'merged', id, progress, curves, stderr, json }  the
//                                            blocks' parts merged (Merge.so_far; json: Merge.result_json
//                                            when `final`, else null)
//   { type: 'scale-job', config, job }       train one whole config in a pool worker (parallel sweep):
//                                            → { type: 'job-progress', job, fraction } … { type: 'job-done', job, json }
//   { type: 'cancel-job' }                   the scale job stops (its Lab freed); a training stays as it was
//   { type: 'export', id }                   → { type: 'export-result', id, json } or { type: 'error', id, message }
//   { type: 'export-file', id, of, format, … } → { type: 'export-file', id, name, text }  a file the core writes
//                                            and names (worker-export.js); a refusal is { type: 'error', id, message }
//   { type: 'figure-words', id, of, … }      → { type: 'figure-words', id, words, pick, stem }  the figures' words
//                                            (worker-export.js)
//   { type: 'crash' }                        calls debug_panic() (for the crash-recovery test)
// The inspector (worker-inspect.js): one run of a config, move by move, beside the Lab. `run` is
// the core's 0-based run (the page's "run 1" is run 0). Every `inspected` answer is
// `{ position, record, row, next, greedy, op?, done?, error }`: the latest move's record (or null),
// Q(S,·) of its state and arm after the update, Q at the next move's state, the greedy tour now;
// `error` is a typed error (or null) and the rest is then absent.
//   { type: 'inspect', id, config, run }     → { type: 'inspected', id, … }  a new inspector, before its first move
//   { type: 'inspect-step', id, op }         → { type: 'inspected', id, op, done, … }  op: 'move' | 'back' |
//                                            'episode' | 'finish'; done: the record moved or taken back,
//                                            the episode `{terminated, steps, reward, distance}`, or null
//   { type: 'inspect-row', id, state, arm, loaded } → { type: 'row', id, row, error }  Q(state,·) of the
//                                            inspected run, or of the loaded table with `loaded: true`
//                                            ({ type: 'error', id, message } when there is none)
//   { type: 'save-q', id }                   → { type: 'saved-q', id, text }  the run's Q-table file (qsd train --save-q)
//   { type: 'load-q', id, bytes }            → { type: 'loaded-q', id, config, play, start, row, text, error }
//                                            bytes: the file's Uint8Array (load_q_bytes; `text` is load_q)
//                                            play: what qsd play --format json prints; row: Q at `start`
//   { type: 'inspect-close' }                frees the inspector and the loaded table
// Worker → page, unprompted:
//   { type: 'ready', schema, qFileMaxBytes } after the wasm has loaded: the core's schema(), q_file_max_bytes()
//   { type: 'load-error', message }          the wasm failed to load
//   { type: 'warm-up', ms, finished, error } the idle warm-up of the training loops ended (warm-up.js):
//                                            finished, or stopped early by real work or an error
//   { type: 'progress', run, progress, curves, stderr, live, running, finished, steps_per_second, job?, part? }
//                                            part: a block's sums so far (Lab.part), for the merge
//                                            steps_per_second: environment steps per second of the
//                                            engine's own time (inside advance()) in this training, 0
//                                            before its first timed slice
//   { type: 'finished', run, json, progress, job?, part? } result_json() of the finished training (a
//                                            block's: json null, part its final sums)
//   { type: 'config-error', message, error, source, job? } the core refused a config ('train',
//                                            'step-episode', or 'sweep' with `job` for a scale-job)
// A typed error is `{ field, allowed, got, message }`: the page finds the control from `field`.
//   { type: 'crashed', message }             the core panicked; the worker closes itself

import init, * as qsd from '../../pkg/qsd.js';
import { createInspectHandler } from './worker-inspect.js';
import { exportFile, figureWords } from './worker-export.js';
import { warmUp } from './warm-up.js';

const SLICE_MS = 16;      // target duration of one advance() at full pace
const REPORT_MS = 100;    // how often progress goes to the page
const SWEEP_STEP_BUDGET = 200_000;

let wasmMemory = null;
/** The inspector's messages (created once plain, typedError and isFatal exist). */
let inspectMessage = null;

/** Current training: one at a time. */
const train = {
  lab: null,
  key: '',          // JSON of the config (and block) the lab was built from
  block: null,      // [start, end] of a split Train's block (train-pool.js), or null: every run
  job: null,        // the page's index of that block, echoed
  run: 0,           // the page's id for this run, echoed in progress messages
  running: false,
  pace: 'max',
  budget: 200_000,  // steps per slice, adapted to SLICE_MS
  lastReport: 0,
  busySteps: 0,     // steps trained inside timed advance() calls…
  busyMs: 0,        // …and the time they took: the throughput meter's figure
};

/** A sweep pool worker's one scale factor: a plain Lab trained to the end. */
const job = { lab: null, id: 0, budget: SWEEP_STEP_BUDGET, lastReport: 0 };

// Yield with a MessageChannel: unlike nested setTimeout(0) it is not clamped
// to 4 ms, and the page's messages still get their turn between slices.
const channel = new MessageChannel();
let sliceQueued = false;
let paceTimer = 0;
channel.port1.onmessage = () => {
  sliceQueued = false;
  guard(runSlice);
};

function queueSlice() {
  if (!sliceQueued) {
    sliceQueued = true;
    channel.port2.postMessage(0);
  }
}

/** wasm-bindgen structs come back as plain objects, but serde maps come back as Map: normalise. */
function plain(value) {
  if (value instanceof Map) return Object.fromEntries([...value].map(([k, v]) => [k, plain(v)]));
  if (Array.isArray(value)) return value.map(plain);
  if (value && typeof value === 'object' && Object.getPrototypeOf(value) === Object.prototype) {
    return Object.fromEntries(Object.entries(value).map(([k, v]) => [k, plain(v)]));
  }
  return value;
}

function errorMessage(e) {
  return e instanceof Error ? e.message : String(e);
}

const NOTHING_TO_EXPORT = 'Nothing to export yet: train to the end first.';

/** The parts of the core's typed error (crate/src/error.rs, `Typed`) the page reads. */
const TYPED_PARTS = ['kind', 'field', 'allowed', 'got', 'bytes', 'limit', 'reason'];

/**
 * The core's typed error as a plain object (an Error's own properties do not survive
 * postMessage): `{kind, field, allowed, got, bytes, limit, reason, message}`. Anything else
 * thrown (a trap, a bug) is kind `internal`, its message its reason.
 */
function typedError(e) {
  const typed = Object.fromEntries(TYPED_PARTS.map((k) => [k, e?.[k] ?? null]));
  if (typed.kind === null) Object.assign(typed, { kind: 'internal', reason: errorMessage(e) });
  return { ...typed, message: errorMessage(e) };
}

// console_error_panic_hook reports a Rust panic through console.error just
// before the trap; remember it so the page can say what went wrong.
let lastPanic = '';
const consoleError = console.error.bind(console);
console.error = (...args) => {
  const text = args.map(String).join(' ');
  if (text.startsWith('panicked at')) lastPanic = text.split('\n').slice(0, 2).join(' ').trim();
  consoleError(...args);
};

/** A trap in wasm (a panic compiled with panic=abort, or `unreachable`) leaves the instance unusable. */
function isFatal(e) {
  return e instanceof WebAssembly.RuntimeError;
}

/**
 * Answer request `msg` as `{type, id, [key]: fn(), error: null}`, or with `[key]: null` and the
 * core's refusal as `error` (its `typedError`). A wasm trap is no refusal: it is thrown on, and
 * ends the worker.
 */
function answer(msg, type, key, fn) {
  let value = null;
  let error = null;
  try {
    value = fn();
  } catch (e) {
    if (isFatal(e)) throw e;
    error = typedError(e);
  }
  self.postMessage({ type, id: msg.id, [key]: value, error });
}

/**
 * Run `fn`. A wasm trap is reported and ends the worker, so the page restarts
 * it with a fresh instance; any other exception is reported as an error.
 */
function guard(fn, id) {
  try {
    fn();
  } catch (e) {
    if (isFatal(e)) {
      self.postMessage({ type: 'crashed', message: lastPanic || `wasm trap: ${errorMessage(e)}` });
      self.close();
      return;
    }
    self.postMessage({ type: 'error', id, message: errorMessage(e), error: typedError(e) });
  }
}

/** A copy of a typed array that is safe to transfer (never wasm memory itself). */
function own(array, Ctor) {
  if (!array) return new Ctor(0);
  if (!(array instanceof Ctor)) return Ctor.from(array);
  return wasmMemory && array.buffer === wasmMemory.buffer ? array.slice() : array;
}

function postProgress() {
  const { lab } = train;
  if (!lab) return;
  const raw = lab.curves();
  const curves = {};
  const transfer = [];
  // Every curve the core reports, by its own names (`success_rate`, `clean_success_rate`, …).
  for (const key of raw instanceof Map ? raw.keys() : Object.keys(raw)) {
    curves[key] = own(raw instanceof Map ? raw.get(key) : raw[key], Float64Array);
    transfer.push(curves[key].buffer);
  }
  // The curves' standard errors over runs, for the 95% bands (the same keys).
  const rawStderr = lab.curves_stderr();
  const stderr = {};
  for (const key of Object.keys(curves)) {
    stderr[key] = own(rawStderr instanceof Map ? rawStderr.get(key) : rawStderr[key], Float64Array);
    transfer.push(stderr[key].buffer);
  }
  const live = own(lab.live_episode(), Uint8Array);
  transfer.push(live.buffer);
  const part = blockPart(transfer);
  self.postMessage({
    ...part,
    type: 'progress',
    run: train.run,
    progress: plain(lab.progress()),
    curves,
    stderr,
    live,
    running: train.running,
    finished: lab.finished,
    steps_per_second: train.busyMs > 0 ? train.busySteps / (train.busyMs / 1000) : 0,
  }, transfer);
  train.lastReport = performance.now();
}

/** A block's `{job, part}` for a message (its sums as bytes, added to `transfer`), or nothing. */
function blockPart(transfer) {
  if (!train.block) return {};
  const part = own(train.lab.part(), Uint8Array);
  transfer.push(part.buffer);
  return { job: train.job, part };
}

function postFinished() {
  const transfer = [];
  const part = blockPart(transfer);
  const json = train.block ? null : train.lab.result_json();
  self.postMessage({ type: 'finished', run: train.run, json, progress: plain(train.lab.progress()), ...part }, transfer);
}

/** The merge of the current split Train (one Merge per config, kept while the config is). */
const merge = { key: '', merge: null };

function merged(msg) {
  const key = JSON.stringify(msg.config);
  if (merge.key !== key) {
    merge.merge?.free();
    merge.merge = null;
    merge.merge = new qsd.Merge(msg.config);
    merge.key = key;
  }
  const parts = msg.parts;
  const sofar = merge.merge.so_far(parts);
  const json = msg.final ? merge.merge.result_json(parts) : null;
  const curves = {};
  const stderr = {};
  const transfer = [];
  for (const [name, into] of [['curves', curves], ['stderr', stderr]]) {
    const raw = sofar[name];
    for (const k of raw instanceof Map ? raw.keys() : Object.keys(raw)) {
      into[k] = own(raw instanceof Map ? raw.get(k) : raw[k], Float64Array);
      transfer.push(into[k].buffer);
    }
  }
  self.postMessage({ type: 'merged', id: msg.id, progress: plain(sofar.progress), curves, stderr, json }, transfer);
}

function stopPaceTimer() {
  clearTimeout(paceTimer);
  paceTimer = 0;
}

/** Schedule the next slice according to the pace. */
function continueTraining() {
  if (!train.running) return;
  if (train.pace === 'max') queueSlice();
  else if (!paceTimer) {
    paceTimer = setTimeout(() => {
      paceTimer = 0;
      guard(runSlice);
    }, 1000 / Number(train.pace));
  }
}

/** The next slice's step budget after a slice of `budget` steps took `dt` ms: steered towards
 * SLICE_MS, by at most 4× per slice. */
function steered(budget, dt) {
  const factor = Math.min(4, Math.max(0.25, SLICE_MS / Math.max(dt, 0.25)));
  return Math.max(1, Math.min(2e9, Math.round(budget * factor)));
}

/** One slice of work: a pool worker's scale job if it has one, otherwise the training. */
function runSlice() {
  if (job.lab) return runJobSlice();
  const { lab } = train;
  if (!lab || !train.running) return;
  const max = train.pace === 'max';
  const before = lab.steps_done();
  const t0 = performance.now();
  const done = lab.advance(max ? train.budget : 1);
  const dt = performance.now() - t0;
  train.busySteps += lab.steps_done() - before;
  train.busyMs += dt;
  if (max) train.budget = steered(train.budget, dt);
  if (done) {
    train.running = false;
    postProgress();
    postFinished();
    return;
  }
  if (train.pace !== 'max' || performance.now() - train.lastReport >= REPORT_MS) postProgress();
  continueTraining();
}

function runJobSlice() {
  const t0 = performance.now();
  const done = job.lab.advance(job.budget);
  job.budget = steered(job.budget, performance.now() - t0);
  if (done) {
    const json = job.lab.result_json();
    job.lab.free();
    job.lab = null;
    self.postMessage({ type: 'job-done', job: job.id, json });
    continueTraining(); // a training running in this worker goes on
    return;
  }
  if (performance.now() - job.lastReport >= REPORT_MS) {
    self.postMessage({ type: 'job-progress', job: job.id, fraction: plain(job.lab.progress()).fraction });
    job.lastReport = performance.now();
  }
  queueSlice();
}

function freeLab() {
  stopPaceTimer();
  if (train.lab) train.lab.free();
  train.lab = null;
  train.key = '';
  train.block = null;
  train.job = null;
  train.running = false;
}

/**
 * Make sure the lab matches `config`: keep an unfinished lab built from the
 * same config (so Train after Pause resumes), otherwise build a new one.
 * @returns {boolean} false when the core refused the config (already reported)
 */
function ensureLab(config, source, block = null, job = null) {
  const key = JSON.stringify([config, block]);
  if (train.lab && train.key === key && !train.lab.finished) return true;
  freeLab();
  try {
    train.lab = block ? qsd.Lab.block(config, block[0], block[1]) : new qsd.Lab(config);
  } catch (e) {
    if (isFatal(e)) throw e;
    self.postMessage({ type: 'config-error', message: errorMessage(e), error: typedError(e), source, job });
    return false;
  }
  train.key = key;
  train.block = block;
  train.job = job;
  train.busySteps = 0;
  train.busyMs = 0;
  return true;
}

function handle(msg) {
  switch (msg.type) {
    case 'geometry':
      self.postMessage({
        type: 'geometry', rows: msg.rows, cols: msg.cols,
        table: plain(qsd.table_geometry(msg.rows, msg.cols)),
        poses: plain(qsd.arm_poses(msg.rows, msg.cols)),
      });
      break;
    case 'resolve':
      self.postMessage({ type: 'resolved', id: msg.id, ...plain(qsd.resolve_config(msg.pairs)) });
      break;
    case 'switch-preset':
      // What choosing a preset makes of the config (the core's: its values, s and the seed kept).
      answer(msg, 'switched', 'config', () => plain(qsd.switch_preset(msg.config, msg.preset)));
      break;
    case 'validate': {
      const error = plain(qsd.validate_config(msg.config)) ?? null;
      // What the core says makes the settings' work impossible or meaningless (they still train).
      const warnings = error ? [] : plain(qsd.config_warnings(msg.config));
      // What the shortest tour depends on (the core's key): the page keeps a tour until it changes.
      const optimumKey = error ? null : qsd.optimum_key(msg.config);
      self.postMessage({ type: 'validated', id: msg.id, error, warnings, optimumKey });
      break;
    }
    case 'compare':
      // The effect of B against the pinned A, from the two results' curves and stderrs (the core's).
      answer(msg, 'compared', 'effect', () => plain(qsd.compare_effect(JSON.parse(msg.a), JSON.parse(msg.b))));
      break;
    case 'plan-sweep':
      answer(msg, 'planned', 'scales', () => Array.from(qsd.plan_sweep(msg.config, msg.scales)));
      break;
    case 'spread':
      // Learning spreads: the inspected run trained again to the end of episode k.
      answer(msg, 'spread', 'spread', () => plain(qsd.learning_spread(msg.config, msg.run, msg.episode)));
      break;
    case 'play':
      // Be the arm: the student's cells so far, scored as the learner's episodes are.
      answer(msg, 'played', 'played', () => plain(qsd.play_moves(msg.config, Uint32Array.from(msg.cells))));
      break;
    case 'train':
      if (msg.pace) train.pace = msg.pace;
      if (!ensureLab(msg.config, 'train', msg.block, msg.job)) break;
      train.run = msg.run ?? 0;
      train.running = true;
      postProgress();
      // The first slice's curves go out at once (a moved slider wants its first curve fast).
      train.lastReport = -Infinity;
      continueTraining();
      break;
    case 'resume':
      if (train.lab && !train.lab.finished) {
        train.running = true;
        continueTraining();
      }
      break;
    case 'pause':
      train.running = false;
      stopPaceTimer();
      postProgress();
      break;
    case 'step-episode': {
      train.running = false;
      stopPaceTimer();
      if (!ensureLab(msg.config, 'step-episode', msg.block, msg.job)) break;
      train.run = msg.run ?? 0;
      const done = train.lab.advance(1);
      postProgress();
      if (done) postFinished();
      break;
    }
    case 'pace':
      train.pace = msg.pace;
      stopPaceTimer();
      continueTraining();
      break;
    case 'reset':
      freeLab();
      self.postMessage({ type: 'reset-done' });
      break;
    case 'optimum':
      answer(msg, 'optimum', 'optimum', () => plain(qsd.optimum(msg.config)));
      break;
    case 'blocks': {
      const flat = qsd.train_blocks(msg.runs, msg.workers);
      const blocks = [];
      for (let i = 0; i < flat.length; i += 2) blocks.push([flat[i], flat[i + 1]]);
      self.postMessage({ type: 'blocks', id: msg.id, blocks });
      break;
    }
    case 'merge':
      merged(msg);
      break;
    case 'assemble':
      self.postMessage({ type: 'assembled', id: msg.id, json: qsd.assemble_sweep(msg.config, msg.reports.map((r) => JSON.parse(r))) });
      break;
    case 'scale-job':
      if (job.lab) job.lab.free();
      job.lab = null;
      try {
        job.lab = new qsd.Lab(msg.config);
      } catch (e) {
        if (isFatal(e)) throw e;
        self.postMessage({ type: 'config-error', message: errorMessage(e), error: typedError(e), source: 'sweep', job: msg.job });
        break;
      }
      job.id = msg.job;
      job.lastReport = performance.now();
      queueSlice();
      break;
    case 'cancel-job':
      if (job.lab) job.lab.free();
      job.lab = null;
      // A training paused in this worker stays paused; a running one goes on.
      if (train.running) continueTraining();
      break;
    case 'export':
      if (train.lab && train.lab.finished) self.postMessage({ type: 'export-result', id: msg.id, json: train.lab.result_json() });
      else self.postMessage({ type: 'error', id: msg.id, message: NOTHING_TO_EXPORT, error: { kind: 'not-ready', field: null, reason: NOTHING_TO_EXPORT, message: NOTHING_TO_EXPORT } });
      break;
    case 'export-file':
      self.postMessage({ type: 'export-file', id: msg.id, ...exportFile(qsd, msg) });
      break;
    case 'figure-words':
      self.postMessage({ type: 'figure-words', id: msg.id, ...plain(figureWords(qsd, msg)) });
      break;
    case 'crash':
      qsd.debug_panic();
      break;
    default:
      inspectMessage ??= createInspectHandler(qsd, plain, typedError, isFatal);
      if (!inspectMessage(msg, (m) => self.postMessage(m))) {
        self.postMessage({ type: 'error', id: msg.id, message: `Unknown message type ${msg.type}` });
      }
  }
}

// Load the wasm once; messages that arrive meanwhile wait for it, in order.
const ready = init({ module_or_path: new URL('../../pkg/qsd_bg.wasm', import.meta.url) }).then(
  (exports) => {
    wasmMemory = exports.memory ?? null;
    self.postMessage({ type: 'ready', schema: plain(qsd.schema()), qFileMaxBytes: qsd.q_file_max_bytes() });
    // While idle, get the training loops optimised before the first Train (warm-up.js).
    warmUp(qsd, () => train.lab !== null || job.lab !== null, (end) => self.postMessage({ type: 'warm-up', ...end }));
    return true;
  },
  (e) => {
    self.postMessage({ type: 'load-error', message: errorMessage(e) });
    return false;
  },
);

self.onmessage = async (event) => {
  if (!(await ready)) return;
  guard(() => handle(event.data), event.data?.id);
};
