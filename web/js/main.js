// Wires the page together: controls ↔ state ↔ URL hash, the training worker,
// the views and the exports. The main thread never trains; it only draws
// what the worker reports, so the page stays responsive.

import { EpisodeAnimator } from './animator.js';
import { ArmView } from './arm-view.js';
import { ChartPanel, keptColor } from './charts.js';
import { Controls } from './controls.js';
import { Engine } from './engine.js';
import { curvesToCsv, download } from './export.js';
import { GridEditor } from './grid-editor.js';
import { gridSize } from './layout.js';
import { say, showEngineError, showRunError, showUrlWarnings } from './notices.js';
import { FIELDS, PRESETS, applyPreset, parseHash, serialiseHash, setPresetDefaults, toConfig } from './state.js';
import { SweepPool, sweepWorkerCount } from './sweep-pool.js';
import { SweepView } from './sweep-view.js';
import { TableView } from './table-view.js';

const $ = (id) => document.getElementById(id);

// ---------------------------------------------------------------- state --

const initial = parseHash(location.hash);
/** The one state object (see state.js). Kept as the same object for its whole life. */
const state = initial.state;
let writtenHash = null;

/** The training run the page is showing. */
const run = {
  id: 0,
  key: '',           // JSON of its config
  config: null,
  status: 'idle',    // 'idle' | 'running' | 'paused' | 'finished' | 'lost'
  curves: null,
  progress: null,
  stepping: false,   // the next progress answers Step episode
};
/** The last finished training (kept through worker restarts). */
let lastResult = null;
/** The last finished sweep, and the one in progress. */
let lastSweep = null;
let sweepActive = null;
/** Curves the user kept for comparison. */
let kept = [];
let keptCount = 0;
/** Arm geometry per grid, from the worker. */
const geometry = new Map();
let coreError = null;
let validateSeq = 0;
let coreDefaultsLoaded = false;
let engineRestarts = 0;
/** The shortest cleaning tour of the shown layout (from the core's optimum), keyed by what it depends on. */
let optimum = null;
let optimumSeq = 0;
/** The config last sent to training (the tests read it). */
let lastTrainConfig = null;
/** How many workers the last sweep used. */
let lastSweepWorkers = 0;
/** The last sweep's worker pool (the tests check Cancel emptied it). */
let lastPool = null;
const WORKER_URL = new URL('./worker.js', import.meta.url);

// ---------------------------------------------------------------- views --

const tableView = new TableView($('table-canvas'));
const armView = new ArmView($('arm-canvas'));
const charts = new ChartPanel(
  { reward: $('chart-reward'), success: $('chart-success'), distance: $('chart-distance') },
  $('legend'),
  (index) => {
    kept.splice(index, 1);
    charts.setKept(kept);
    say(`Removed a kept curve; ${kept.length} left.`, true);
  },
);
const sweepView = new SweepView({
  successBody: $('sweep-success'), distanceBody: $('sweep-distance'), canvas: $('chart-normalised'),
  legend: $('normalised-legend'), summary: $('sweep-summary'),
});
const animator = new EpisodeAnimator((frame) => {
  tableView.setFrame(frame);
  armView.setFrame(frame);
  $('anim-caption').textContent = frame.label || 'No episode yet.';
});
animator.setSpeed(state.speed);

const controls = new Controls(state, onFieldChange, updateButtons);
const gridEditor = new GridEditor({ rows: $('f-rows'), cols: $('f-cols'), cells: $('cell-editor') }, state, onFieldChange);

/** Show the state in every control, the layout editor included. */
function showControls() {
  controls.show();
  gridEditor.show();
}

// Clicking a cell of the table picture toggles an object there (the layout
// editor's buttons do the same from the keyboard).
$('table-canvas').addEventListener('click', (e) => {
  const rect = e.currentTarget.getBoundingClientRect();
  const g = tableView.cellAt(e.clientX - rect.left, e.clientY - rect.top);
  if (g !== null) gridEditor.toggle(g);
});

// ------------------------------------------------------------ the hash --

function writeHash() {
  const hash = serialiseHash(state);
  if (hash === writtenHash) return;
  writtenHash = hash;
  history.replaceState(null, '', `#${hash}`);
}

/**
 * Load a hash into the state (on a pasted link, and once the core's
 * defaults are known, since a link only names what differs from them).
 */
function loadHash(hash, { warn = true } = {}) {
  const { state: parsed, warnings } = parseHash(hash);
  for (const key of Object.keys(state)) delete state[key];
  Object.assign(state, parsed);
  if (warn) showUrlWarnings(warnings);
  showControls();
  applyPageSettings();
  gridChanged();
  requestValidation();
}

window.addEventListener('hashchange', () => {
  if (location.hash.replace(/^#/, '') === writtenHash) return;
  loadHash(location.hash);
  writeHash();
  settingsChangedDuringRun();
});

// ------------------------------------------------------------ controls --

/** What one unit of `dmetric` is under each distance model (the core's `DistanceModel`). */
const DISTANCE_UNITS = {
  euclidean: 'cells moved',
  'paper-literal': 'units of the paper’s Algorithm 2',
  metres: 'metres moved',
  joint: 'radians of joint motion',
  time: 'seconds of arm motion',
};

function applyPageSettings() {
  document.body.classList.toggle('classroom', Boolean(state.classroom));
  animator.setSpeed(state.speed);
  charts.setDistanceView(state.distance_view);
  const perEpisode = state.distance_view === 'episode';
  const unit = DISTANCE_UNITS[state.distance] ?? DISTANCE_UNITS.euclidean;
  $('distance-title').textContent = perEpisode ? 'Average distance per episode' : 'Average distance';
  $('distance-what').textContent = perEpisode ? `${unit} in a whole episode; the dashed line is the shortest tour.` : `${unit} per step (the paper’s measure). A larger s should push it down.`;
}

function onFieldChange(name) {
  if (name === 'preset') {
    applyPreset(state, state.preset);
    showControls();
    gridChanged();
  }
  if (name === 'grid' || name === 'objects') gridChanged();
  writeHash();
  if (name === 'pace') engine.post({ type: 'pace', pace: state.pace });
  if (['speed', 'classroom', 'distance_view', 'distance'].includes(name)) applyPageSettings();
  if (FIELDS[name].config) {
    showRunError(null);
    requestValidation();
    settingsChangedDuringRun();
  }
  updateButtons();
}

/** A config change while training restarts it with the new settings (drag s, watch the curves). */
function settingsChangedDuringRun() {
  const key = JSON.stringify(toConfig(state));
  if (key === run.key) return;
  if (run.status === 'running' && !configProblem()) startTraining();
  else if (run.status === 'paused') say('Settings changed: Train starts a new run with them.', true);
}

/** Ask the core to check the whole config (it knows cross-field rules). */
function requestValidation() {
  if (!engine.ready) return;
  const seq = ++validateSeq;
  engine.request({ type: 'validate', config: toConfig(state) }).then(
    (answer) => {
      if (seq !== validateSeq) return;
      coreError = answer.error;
      // A layout problem (too large a Q-table, no free cell, …) shows next to
      // the layout editor; anything else under the settings.
      const layout = Boolean(coreError) && /^(grid|objects|start)\b/.test(coreError);
      const text = coreError ? `The core refuses these settings: ${coreError}` : '';
      $('layout-error').textContent = layout ? text : '';
      $('layout-error').hidden = !layout;
      $('core-error').textContent = layout ? '' : text;
      $('core-error').hidden = !coreError || layout;
      if (coreError) showOptimum(null);
      else requestOptimum();
      updateButtons();
    },
    () => {},
  );
}

/** The fields the shortest tour depends on (not s, α, …). */
function optimumKey(config) {
  return JSON.stringify([config.grid, config.objects, config.distance, config.start]);
}

/** Ask the core for the shortest tour of a valid layout (cheap: Held–Karp over at most the Q-table limit). */
function requestOptimum() {
  const config = toConfig(state);
  const key = optimumKey(config);
  if (optimum?.key === key) return showOptimum(optimum);
  const seq = ++optimumSeq;
  engine.request({ type: 'optimum', config }).then(
    (answer) => {
      if (seq !== optimumSeq) return;
      showOptimum(answer.optimum ? { key, ...answer.optimum } : null);
    },
    () => {},
  );
}

/** Draw (or clear) the shortest tour's reference line. */
function showOptimum(opt) {
  optimum = opt;
  const perStep = opt && opt.optimal_steps > 0 ? opt.optimal_tour_length / opt.optimal_steps : null;
  charts.setReference(perStep, opt ? opt.optimal_tour_length : null);
  $('reference-label').textContent = perStep === null ? 'shortest tour: not known' : `shortest tour (${perStep.toFixed(3)} per step, ${opt.optimal_tour_length.toFixed(2)} in all)`;
  updateButtons();
}

/** Why Train cannot start now, or null. */
function configProblem() {
  const bad = controls.firstInvalid();
  if (bad) return { message: `Fix ${FIELDS[bad.name].label} first: ${bad.message}`, field: bad.name };
  // A refused layout sends the keyboard to the layout editor, where the message is.
  if (coreError) return { message: `The core refuses these settings: ${coreError}`, focusId: /^(grid|objects)\b/.test(coreError) ? 'f-rows' : null };
  return null;
}

function setAvailable(id, available) {
  $(id).setAttribute('aria-disabled', available ? 'false' : 'true');
}

function updateButtons() {
  // Train, Step episode and Run sweep always take a press: when they cannot
  // act they say why (and focus the bad control), which a greyed-out button cannot.
  $('train').classList.toggle('blocked', Boolean(configProblem()) || !engine.ready || Boolean(sweepActive));
  setAvailable('pause', run.status === 'running');
  setAvailable('reset', run.status !== 'idle' || Boolean(sweepActive));
  setAvailable('cancel-sweep', Boolean(sweepActive));
  setAvailable('export-json', Boolean(lastResult));
  setAvailable('export-csv', Boolean(run.curves || lastResult));
  setAvailable('show-greedy', Boolean(lastResult));
  setAvailable('show-optimum', Boolean(optimum));
  setAvailable('keep', Boolean(run.curves));
  setAvailable('clear-kept', kept.length > 0);
  setAvailable('use-optimum', Boolean(lastSweep));
  setAvailable('export-sweep', Boolean(lastSweep));
}

// ----------------------------------------------------------- geometry --

let shownGrid = null;
/** Show the state's grid (asking the worker for its arm poses the first time). */
function gridChanged() {
  const { rows, cols } = gridSize(state.grid);
  const g = geometry.get(state.grid);
  tableView.setGrid(rows, cols, state.objects, g?.poses ?? null);
  armView.setGeometry(g?.table ?? null, g?.poses ?? null, state.objects);
  // An episode of another grid means nothing on this one.
  if (shownGrid !== state.grid) animator.clear();
  shownGrid = state.grid;
  if (!g) engine.post({ type: 'geometry', rows, cols });
}

// ------------------------------------------------------------ training --

function newRun(config) {
  run.id += 1;
  run.key = config ? JSON.stringify(config) : '';
  run.config = config;
  run.curves = null;
  run.progress = null;
  run.status = 'idle';
}

function refuse(problem) {
  showRunError(problem.message);
  say(problem.message, true);
  if (problem.field) controls.focus(problem.field);
  else if (problem.focusId) $(problem.focusId).focus();
}

/** Checks shared by Train, Step episode and Run sweep. */
function canStart() {
  if (!engine.ready) {
    refuse({ message: 'The training engine is still loading; try again in a moment.' });
    return false;
  }
  if (sweepActive) {
    refuse({ message: 'A sweep is running: wait for it or press Cancel.' });
    return false;
  }
  const problem = configProblem();
  if (problem) {
    refuse(problem);
    return false;
  }
  showRunError(null);
  return true;
}

function startTraining() {
  const config = toConfig(state);
  const key = JSON.stringify(config);
  // Train after Pause (same settings) resumes; anything else starts afresh.
  if (!(run.key === key && run.status === 'paused')) newRun(config);
  run.status = 'running';
  run.stepping = false;
  lastTrainConfig = config;
  engine.post({ type: 'train', config, pace: state.pace, run: run.id });
  say('Training…', true);
  updateButtons();
}

$('train').addEventListener('click', () => {
  if (run.status === 'running') return say('Already training.', true);
  if (canStart()) startTraining();
});

$('pause').addEventListener('click', () => {
  if (run.status !== 'running') return say('Nothing is training.', true);
  engine.post({ type: 'pause' });
  run.status = 'paused';
  updateButtons();
});

$('step').addEventListener('click', () => {
  if (!canStart()) return;
  const config = toConfig(state);
  const key = JSON.stringify(config);
  if (!(run.key === key && (run.status === 'paused' || run.status === 'running'))) newRun(config);
  run.status = 'paused';
  run.stepping = true;
  lastTrainConfig = config;
  engine.post({ type: 'step-episode', config, run: run.id });
  updateButtons();
});

$('reset').addEventListener('click', () => {
  engine.post({ type: 'reset' });
  if (sweepActive) cancelSweep();
  $('gap-text').hidden = true;
  newRun(null);
  lastResult = null;
  charts.setCurrent(null, '');
  animator.clear();
  $('current-label').textContent = 'current run';
  say('Reset. Press Train to start.', true);
  updateButtons();
});

/** The layout in a label: nothing for the paper's 3×3, else "4x4" or "3x3, objects 2,7". */
function layoutLabel(config) {
  const objects = (config.objects ?? []).join(',') || 'none';
  const paper = Object.values(PRESETS).find((p) => p.grid === config.grid);
  const paperObjects = { '3x3': '4', '4x4': '5,6,9,10' }[config.grid];
  if (config.grid === '3x3' && objects === '4') return '';
  if (paper && objects === paperObjects) return `, ${config.grid}`;
  return `, ${config.grid} objects ${objects}`;
}

/** A run's label, e.g. "qsd, s = 0.10, joint" (what Keep puts in the legend). */
function runLabel(config, finished) {
  return `${config.algorithm}, s = ${config.scale.toFixed(2)}, ${config.distance}${layoutLabel(config)}${finished ? '' : ' (partial)'}`;
}

function progressText(p, verb) {
  const blocked = p.block_end - p.block_start < p.runs ? ` (runs ${p.block_start + 1}–${p.block_end} of ${p.runs})` : '';
  return `${verb}: episode ${p.episode} of ${p.episodes}${blocked}`;
}

function onProgress(msg) {
  if (msg.run !== run.id) return; // from a run the page has moved on from
  run.curves = msg.curves;
  run.progress = msg.progress;
  if (!msg.running && run.status === 'running' && !msg.finished) run.status = 'paused';
  charts.setCurrent(msg.curves, `${runLabel(run.config, msg.finished)} (current)`);
  $('current-label').textContent = `current run: ${runLabel(run.config, msg.finished)}`;
  const p = msg.progress;
  if (!msg.finished) say(progressText(p, run.status === 'running' ? 'Training' : 'Paused'), run.status !== 'running');
  if (msg.live && msg.live.length) {
    const meta = { kind: run.stepping ? 'step' : 'live', label: `Live ε-greedy episode ${p.episode} of run ${p.block_start + 1}` };
    if (run.stepping) animator.play(msg.live, meta);
    else animator.offer(msg.live, meta);
  }
  run.stepping = false;
  updateButtons();
}

function onFinished(msg) {
  if (msg.run !== run.id) return;
  run.status = 'finished';
  const parsed = JSON.parse(msg.json);
  lastResult = { json: msg.json, config: run.config, parsed };
  const g = parsed.greedy;
  const greedy = g
    ? ` Greedy policy: ${g.terminated ? 'cleans the table' : 'does not clean the table'} in ${g.sequence.length} moves, distance ${Number(g.sequence_distance).toFixed(2)}.`
    : '';
  const gap = gapText(g);
  $('gap-text').textContent = gap;
  $('gap-text').hidden = !gap;
  say(`Finished: ${run.config.runs} runs × ${run.config.episodes} episodes.${greedy}${gap ? ` ${gap}` : ''}`, true);
  updateButtons();
}

/** How far the greedy policy is from the shortest tour, as a sentence ('' when the result has no optimum). */
function gapText(g) {
  if (!g || !Number.isFinite(g.optimal_tour_length)) return '';
  const best = g.optimal_tour_length.toFixed(2);
  if (g.gap === null || g.gap === undefined || !Number.isFinite(g.gap)) return `The greedy policy does not clean the table, so it cannot be compared with the shortest tour (${best}).`;
  const pct = Math.round(g.gap * 100);
  if (pct <= 0) return `The greedy policy moves as little as the shortest tour (${best}).`;
  return `The greedy policy moves ${pct}% further than the shortest tour (${best}).`;
}

$('show-optimum').addEventListener('click', () => {
  if (!optimum) return say('The shortest tour is not known for these settings (fix them first).', true);
  const { tour, optimal_tour_length: length } = optimum;
  animator.play(tour, { kind: 'optimum', label: `Shortest tour: ${tour.length} moves, distance ${length.toFixed(2)}` });
  say(`Showing the shortest tour: ${tour.map((c) => `G${c + 1}`).join(' → ')}.`, true);
});

$('show-greedy').addEventListener('click', () => {
  if (!lastResult) return say('Train to the end first: the greedy policy comes from a finished run.', true);
  if (lastResult.config.grid !== state.grid) return say(`The last result is for the ${lastResult.config.grid} grid; train this grid first.`, true);
  const g = lastResult.parsed.greedy;
  animator.play(g.sequence, { kind: 'greedy', label: `Greedy policy (${runLabel(lastResult.config, true)}): ${g.sequence.length} moves, distance ${Number(g.sequence_distance).toFixed(2)}` });
});

// ---------------------------------------------------------- keep curves --

$('keep').addEventListener('click', () => {
  if (!run.curves) return say('Nothing to keep yet: train first.', true);
  const label = runLabel(run.config, run.status === 'finished');
  const clone = Object.fromEntries(Object.entries(run.curves).map(([k, v]) => [k, Float64Array.from(v)]));
  kept.push({ label, color: keptColor(keptCount++), curves: clone });
  charts.setKept(kept);
  say(`Kept the curve ${label}.`, true);
  updateButtons();
});

$('clear-kept').addEventListener('click', () => {
  kept = [];
  charts.setKept(kept);
  say('Cleared the kept curves.', true);
  updateButtons();
});

// --------------------------------------------------------------- sweep --

$('run-sweep').addEventListener('click', () => {
  if (controls.invalid.has('scales')) return refuse({ message: `Fix Scales first: ${controls.invalid.get('scales')}`, field: 'scales' });
  if (!canStart()) return;
  // A sweep pauses the training, as before: the pool wants the cores.
  if (run.status === 'running') {
    engine.post({ type: 'pause' });
    run.status = 'paused';
  }
  const scales = [...state.scales];
  const config = toConfig(state);
  const workers = sweepWorkerCount(scales.length);
  lastSweepWorkers = workers;
  const active = { scales, config, workers, pool: null };
  sweepActive = active;
  active.pool = new SweepPool(WORKER_URL, config, scales, workers, {
    onProgress(fraction, done) {
      if (sweepActive !== active) return;
      $('sweep-progress').value = fraction;
      say(`Sweep: ${done} of ${scales.length} scale factors done (${workers} worker${workers === 1 ? '' : 's'}), ${Math.round(fraction * 100)}% done`);
    },
    onDone(reports) {
      if (sweepActive !== active) return;
      // One worker (the page's engine) builds the sweep JSON from the per-scale results.
      engine.request({ type: 'assemble', config, reports }).then(
        (answer) => { if (sweepActive === active) onSweepDone(answer.json); },
        (e) => { if (sweepActive === active) sweepFailed(e.message); },
      );
    },
    onError(message) {
      if (sweepActive === active) sweepFailed(message);
    },
  });
  lastPool = active.pool;
  $('sweep-progress').value = 0;
  say(`Sweep: starting ${scales.length} scale factors on ${workers} worker${workers === 1 ? '' : 's'}…`, true);
  updateButtons();
});

/** Stop every sweep worker and forget the sweep. */
function cancelSweep() {
  sweepActive?.pool?.stop();
  sweepActive = null;
  $('sweep-progress').value = 0;
}

function sweepFailed(message) {
  cancelSweep();
  showRunError(`The sweep failed: ${message}`);
  say(`The sweep failed: ${message}`, true);
  updateButtons();
}

$('cancel-sweep').addEventListener('click', () => {
  if (!sweepActive) return say('No sweep is running.', true);
  cancelSweep();
  say('Sweep cancelled.', true);
  updateButtons();
});

function onSweepDone(json) {
  sweepActive = null;
  lastSweep = { json, parsed: JSON.parse(json) };
  $('sweep-progress').value = 1;
  sweepView.show(lastSweep.parsed);
  const opt = lastSweep.parsed.optimum_scale;
  say(Number.isFinite(opt) ? `Sweep finished: optimum s = ${opt.toFixed(2)}` : 'Sweep finished.', true);
  updateButtons();
}

$('use-optimum').addEventListener('click', () => {
  const opt = lastSweep?.parsed.optimum_scale;
  if (!Number.isFinite(opt)) return say('Run a sweep first.', true);
  state.scale = opt;
  showControls();
  onFieldChange('scale');
  say(`Scale factor s set to the optimum, ${opt}.`, true);
});

// -------------------------------------------------------------- export --

$('export-json').addEventListener('click', () => {
  if (!lastResult) return say('Nothing to export yet: train to the end first.', true);
  download('qsd-train.json', lastResult.json, 'application/json');
  say('Downloaded qsd-train.json.', true);
});

$('export-csv').addEventListener('click', () => {
  const curves = run.curves ?? lastResult?.parsed.curves;
  if (!curves) return say('Nothing to export yet: train first.', true);
  download('qsd-train.csv', curvesToCsv(curves), 'text/csv');
  say('Downloaded qsd-train.csv.', true);
});

$('export-figures').addEventListener('click', async () => {
  const format = $('figure-format').value;
  const files = await charts.figures(format);
  const sweepFigure = await sweepView.figure(format);
  if (sweepFigure) files.push(sweepFigure);
  for (const f of files) download(f.name, f.blob);
  say(`Downloaded ${files.map((f) => f.name).join(', ')}.`, true);
});

$('export-sweep').addEventListener('click', () => {
  if (!lastSweep) return say('Run a sweep first.', true);
  download('qsd-sweep.json', lastSweep.json, 'application/json');
  say('Downloaded qsd-sweep.json.', true);
});

$('copy-link').addEventListener('click', async () => {
  writeHash();
  try {
    await navigator.clipboard.writeText(location.href);
    say('Link copied: it opens the lab with these settings.', true);
  } catch {
    say(`Copy this link: ${location.href}`, true);
  }
});

$('dismiss-url-warnings').addEventListener('click', () => { $('url-warnings').hidden = true; });
$('dismiss-engine-error').addEventListener('click', () => { $('engine-error').hidden = true; });
$('retry-engine').addEventListener('click', () => engine.retry());

// -------------------------------------------------------------- engine --

function onMessage(msg) {
  switch (msg.type) {
    case 'ready':
      if (!coreDefaultsLoaded) {
        // Re-read the link now that the core's own defaults are known. (Not
        // after a restart: that would wipe what the user is typing.)
        coreDefaultsLoaded = true;
        for (const [preset, config] of Object.entries(msg.defaults)) setPresetDefaults(preset, config, msg.scales?.[preset]);
        loadHash(location.hash, { warn: false });
        writeHash();
      } else {
        requestValidation();
      }
      say(engineRestarts > 0 ? 'Training engine restarted. Press Train to train again.' : 'Ready. Press Train to start.', true);
      updateButtons();
      break;
    case 'geometry':
      geometry.set(`${msg.rows}x${msg.cols}`, msg);
      if (state.grid === `${msg.rows}x${msg.cols}`) {
        tableView.setGrid(msg.rows, msg.cols, state.objects, msg.poses);
        armView.setGeometry(msg.table, msg.poses, state.objects);
      }
      break;
    case 'progress':
      onProgress(msg);
      break;
    case 'finished':
      onFinished(msg);
      break;
    case 'config-error':
      if (msg.source === 'sweep') sweepActive = null;
      else if (run.status === 'running' || run.status === 'paused') run.status = 'idle';
      showRunError(`The core refused these settings: ${msg.message}`);
      say(`Could not start: ${msg.message}`, true);
      updateButtons();
      break;
    case 'reset-done':
      break;
    case 'error':
      showEngineError(`The training engine reported an error: ${msg.message}`);
      break;
    default:
      break;
  }
}

const engine = new Engine(new URL('./worker.js', import.meta.url), {
  onMessage,
  onCrash({ message, loaded, willRestart }) {
    // Whatever was training is gone with the worker; everything the page
    // holds (settings, kept curves, the last result, the shown curves) stays.
    if (run.status === 'running' || run.status === 'paused') run.status = 'lost';
    if (loaded) engineRestarts += 1;
    // A sweep runs in its own workers and carries on.
    if (loaded) {
      showEngineError(`The training engine crashed (${message}) and was restarted. Your settings, kept curves and last results are safe; the run in progress was lost, so press Train to start it again.`);
    } else if (willRestart) {
      showEngineError(`The training engine failed to load (${message}); retrying…`);
    } else {
      showEngineError(`The training engine could not be loaded (${message}). The page must be served over http from the web/ folder, with web/pkg built by scripts/build-wasm.sh.`, true);
    }
    say(willRestart ? 'Restarting the training engine…' : 'The training engine is not available.', true);
    updateButtons();
  },
  onRestart() {
    geometry.clear();
    gridChanged();
    updateButtons();
  },
});

// ------------------------------------------------------------ start up --

showControls();
applyPageSettings();
gridChanged();
showUrlWarnings(initial.warnings);
updateButtons();

// A small hook for the browser tests (and the curious, from the console).
window.qsdLab = {
  state,
  crashWorker: () => engine.post({ type: 'crash' }),
  charts, // the chart panel: tests draw synthetic curves through it and read its redraw count
  get run() { return { ...run }; },
  get lastResultJson() { return lastResult?.json ?? null; },
  get keptCount() { return kept.length; },
  get engineReady() { return engine.ready; },
  /** The shortest tour's distance per step drawn on the distance chart, or null. */
  get reference() { return charts.reference?.perStep ?? null; },
  get optimum() { return optimum; },
  get lastTrainConfig() { return lastTrainConfig; },
  get sweepWorkers() { return lastSweepWorkers; },
  /** Sweep workers alive now (0 after Cancel or the end of a sweep). */
  get sweepRunningWorkers() { return lastPool?.workers.length ?? 0; },
  get armPoseCount() { return geometry.get(state.grid)?.poses?.length ?? 0; },
};
