// Wires the page together: controls ↔ state ↔ URL hash, the training worker,
// the views and the exports. The main thread never trains; it only draws
// what the worker reports, so the page stays responsive.

import { EpisodeAnimator } from './animator.js';
import { ArmView } from './arm-view.js';
import { ChartPanel, keptColor } from './charts.js';
import { Controls } from './controls.js';
import { Engine } from './engine.js';
import { curvesToCsv, download } from './export.js';
import { gridSize } from './layout.js';
import { say, showEngineError, showRunError, showUrlWarnings } from './notices.js';
import { FIELDS, PRESETS, applyPreset, parseHash, serialiseHash, setPresetDefaults, toConfig } from './state.js';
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
  controls.show();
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

function applyPageSettings() {
  document.body.classList.toggle('classroom', Boolean(state.classroom));
  animator.setSpeed(state.speed);
}

function onFieldChange(name) {
  if (name === 'preset') {
    applyPreset(state, state.preset);
    controls.show();
    gridChanged();
  }
  writeHash();
  if (name === 'pace') engine.post({ type: 'pace', pace: state.pace });
  if (name === 'speed' || name === 'classroom') applyPageSettings();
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
      $('core-error').textContent = coreError ? `The core refuses these settings: ${coreError}` : '';
      $('core-error').hidden = !coreError;
      updateButtons();
    },
    () => {},
  );
}

/** Why Train cannot start now, or null. */
function configProblem() {
  const bad = controls.firstInvalid();
  if (bad) return { message: `Fix ${FIELDS[bad.name].label} first: ${bad.message}`, field: bad.name };
  if (coreError) return { message: `The core refuses these settings: ${coreError}` };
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
  engine.post({ type: 'step-episode', config, run: run.id });
  updateButtons();
});

$('reset').addEventListener('click', () => {
  engine.post({ type: 'reset' });
  if (sweepActive) engine.post({ type: 'cancel-sweep' });
  newRun(null);
  lastResult = null;
  charts.setCurrent(null, '');
  animator.clear();
  $('current-label').textContent = 'current run';
  say('Reset. Press Train to start.', true);
  updateButtons();
});

function runLabel(config, finished) {
  const grid = config.preset === 'paper-3x3' ? '' : `, ${PRESETS[config.preset].label.replace('Paper ', '')}`;
  return `s = ${config.scale.toFixed(2)}${grid}${finished ? '' : ' (partial)'}`;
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
  say(`Finished: ${run.config.runs} runs × ${run.config.episodes} episodes.${greedy}`, true);
  updateButtons();
}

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
  if (run.status === 'running') run.status = 'paused'; // the worker pauses training for the sweep
  sweepActive = { scales: [...state.scales], config: toConfig(state) };
  engine.post({ type: 'sweep', config: sweepActive.config, scales: sweepActive.scales });
  $('sweep-progress').value = 0;
  say(`Sweep: starting ${sweepActive.scales.length} scale factors…`, true);
  updateButtons();
});

$('cancel-sweep').addEventListener('click', () => {
  if (!sweepActive) return say('No sweep is running.', true);
  engine.post({ type: 'cancel-sweep' });
});

function onSweepProgress(p) {
  if (!sweepActive) return;
  $('sweep-progress').value = p.fraction;
  const i = Math.min(p.scale_index, sweepActive.scales.length - 1);
  say(`Sweep: s = ${sweepActive.scales[i]} (${i + 1} of ${p.scales}), ${Math.round(p.fraction * 100)}% done`);
}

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
  controls.show();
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
    case 'sweep-progress':
      onSweepProgress(msg.progress);
      break;
    case 'sweep-done':
      onSweepDone(msg.json);
      break;
    case 'sweep-cancelled':
      sweepActive = null;
      $('sweep-progress').value = 0;
      say('Sweep cancelled.', true);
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
    if (sweepActive) {
      sweepActive = null;
      $('sweep-progress').value = 0;
    }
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

controls.show();
applyPageSettings();
gridChanged();
showUrlWarnings(initial.warnings);
updateButtons();

// A small hook for the browser tests (and the curious, from the console).
window.qsdLab = {
  state,
  crashWorker: () => engine.post({ type: 'crash' }),
  get run() { return { ...run }; },
  get lastResultJson() { return lastResult?.json ?? null; },
  get keptCount() { return kept.length; },
  get engineReady() { return engine.ready; },
};
