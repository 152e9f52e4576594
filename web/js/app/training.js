// The training run the page shows: Train, Pause, Step episode and Reset, and
// what the worker reports back (progress, the finished result, a refused
// config, a crash under a run). The worker trains; this only keeps the
// session's run in step and draws it.

import { toConfig } from './state.js';
import { say, showRunError } from './notices.js';
import { allRunsText, gapText, progressText, runNames } from './labels.js';
import { focusFor } from './core-fields.js';
import { createMeter } from '../views/meter.js';

const $ = (id) => document.getElementById(id);

/** How long a control must be still before the page retrains by itself (a slider sends many inputs). */
const RETRAIN_DELAY_MS = 80;

/**
 * Runs of the preview trained at once on each move of a dragged s slider: its curves are drawn
 * (labelled a preview), never kept, exported or saved, and the full run replaces it when the
 * slider is released.
 */
export const PREVIEW_RUNS = 100;

/** @param {object} app the page (main.js) */
export function createTraining(app) {
  const { session, views } = app;
  const { run } = session;
  const meter = createMeter($('meter'));

  /** Forget the shown run and start a new one for `config` (null: none); `preview`: a drag's preview. */
  function newRun(config, preview = false) {
    run.id += 1;
    run.preview = preview;
    run.key = config ? JSON.stringify(config) : '';
    run.config = config;
    run.curves = null;
    run.stderr = null;
    run.progress = null;
    run.status = 'idle';
    meter.hide();
  }

  function startTraining({ preview = false } = {}) {
    const full = toConfig(session.state);
    const config = preview ? { ...full, runs: Math.min(full.runs, PREVIEW_RUNS) } : full;
    const key = JSON.stringify(config);
    // Train after Pause (same settings) resumes; anything else starts afresh, with the
    // last finished run drawn behind it as the "before" ghost.
    const pool = app.engine.pool;
    const resumes = !preview && run.key === key && run.status === 'paused' && pool.holds(run.id);
    if (!resumes) {
      newRun(config, preview);
      views.charts.setEpisodes(config.episodes);
      showGhost(JSON.stringify(full));
    }
    session.retrainBlocked = false;
    session.statusAbout = null;
    run.status = 'running';
    run.stepping = false;
    if (!preview) session.trainConfig = config;
    // Split over the pool's workers (train-pool.js): the same result for any number of them.
    if (resumes) pool.resume(session.state.pace);
    else pool.start(config, run.id, preview ? 'max' : session.state.pace, session.state.workers);
    say(preview ? `Preview of ${config.runs} runs…` : 'Training…', true);
  }

  /**
   * The "before" ghost of a new run for `key`: the result the user started from (the one
   * finished when the current edit began, settings.js `ghostBase`), not the previous tick of
   * a drag. None when it is this run's config or a kept curve already (never a curve twice).
   */
  function showGhost(key) {
    const base = session.ghostBase ?? session.result;
    const ghostKey = base && JSON.stringify(base.config);
    if (base && ghostKey !== key && !session.kept.some((k) => k.key === ghostKey)) {
      const { label, plain } = runNames(base.config, true);
      views.charts.setGhost(base.parsed.curves, label, plain, base.parsed.curves_stderr, ghostKey);
    }
    else views.charts.setGhost(null);
  }

  /**
   * A config change: with "Retrain when a setting changes" (or while training) a new run
   * starts by itself once the control has been still for RETRAIN_DELAY_MS; otherwise what
   * describes the last run says it is the last run's, not these settings'.
   */
  function settingsChanged() {
    clearTimeout(session.retrainTimer);
    session.retrainTimer = 0;
    const config = toConfig(session.state);
    if (JSON.stringify(config) === run.key) return;
    const auto = session.state.auto || run.status === 'running';
    if (!auto) {
      markStale();
      if (run.status === 'paused') say('Settings changed: Train starts a new run with them.', true);
      return;
    }
    // A dragged s slider: a preview of fewer runs at once, on every move; the full run follows
    // its release (actions.dragEnded calls this again).
    const preview = session.dragging && config.runs > PREVIEW_RUNS;
    session.retrainTimer = setTimeout(() => {
      session.retrainTimer = 0;
      if (JSON.stringify(toConfig(session.state)) === run.key) return;
      if (!app.engine.ready || session.sweep.active || app.validation.configProblem()) {
        markStale();
        return app.store.changed();
      }
      if (!app.validation.confirmLongRun(toConfig(session.state), 1, 1, { ask: false })) {
        if (run.status === 'running') {
          app.engine.pool.pause();
          run.status = 'paused';
        }
        markStale();
        return app.store.changed();
      }
      startTraining({ preview: preview && session.dragging });
      app.store.changed();
    }, preview ? 0 : RETRAIN_DELAY_MS);
  }

  /** The settings changed and no run follows by itself: the status says the numbers are the last run's. */
  function markStale() {
    session.retrainBlocked = true;
  }

  /** Train: start the settings' run, or resume it after Pause (once the controls are read). */
  async function train() {
    await views.controls.settled();
    if (run.status === 'running') return say('Already training.', true);
    if (!app.validation.canStart()) return;
    const config = toConfig(session.state);
    const resumes = run.key === JSON.stringify(config) && run.status === 'paused';
    if (resumes || app.validation.confirmLongRun(config)) startTraining();
  }

  function pause() {
    if (run.status !== 'running') return say('Nothing is training.', true);
    app.engine.pool.pause();
    run.status = 'paused';
  }

  /** Step episode: one episode more of the settings' run (a new run when the settings changed). */
  async function stepEpisode() {
    await views.controls.settled();
    if (!app.validation.canStart()) return;
    const config = toConfig(session.state);
    const key = JSON.stringify(config);
    const pool = app.engine.pool;
    const goesOn = run.key === key && (run.status === 'paused' || run.status === 'running') && pool.holds(run.id);
    if (!goesOn) newRun(config);
    run.status = 'paused';
    run.stepping = true;
    session.trainConfig = config;
    if (goesOn) pool.step();
    else pool.start(config, run.id, session.state.pace, session.state.workers, 'step');
  }

  /** Reset: no run and no result (the sweep is the action's to cancel). */
  function reset() {
    app.engine.pool.reset();
    newRun(null);
    session.result = null;
    session.ghostBase = null;
    session.statusAbout = null;
    views.animator.clear();
    views.charts.setGhost(null);
    say('Reset. Press Train to start.', true);
  }

  $('train').addEventListener('click', () => app.actions.train());
  $('pause').addEventListener('click', () => app.actions.pause());
  $('step').addEventListener('click', () => app.actions.stepEpisode());
  $('reset').addEventListener('click', () => app.actions.reset());

  /** The worker's `progress`: new curves, a live episode, and Paused when the worker stopped. */
  function onProgress(msg) {
    if (msg.run !== run.id) return; // from a run the page has moved on from
    run.curves = msg.curves;
    run.stderr = msg.stderr;
    run.progress = msg.progress;
    // The page's own speed, for the next estimate of a long run.
    if (msg.steps_per_second > 0 && msg.finished) session.stepsPerSecond = msg.steps_per_second;
    meter.show(msg.steps_per_second);
    if (!msg.running && run.status === 'running' && !msg.finished) run.status = 'paused';
    const p = msg.progress;
    if (!msg.finished) say(progressText(p, run.status === 'running' ? 'Training' : 'Paused'), run.status !== 'running');
    // Be the arm's episode keeps the pictures while the student plays.
    if (msg.live && msg.live.length && !session.play) {
      // Named as a training episode, not "live": the animation may still be playing it after
      // the training has finished.
      // A split Train's episode is its block's (msg.liveBlock: where that block's Lab is).
      const b = msg.liveBlock ?? p;
      const meta = { kind: run.stepping ? 'step' : 'live', label: `Training episode ${b.episode} of run ${b.block_start + 1} (ε-greedy)` };
      if (run.stepping) views.animator.play(msg.live, meta);
      else views.animator.offer(msg.live, meta);
    }
    run.stepping = false;
  }

  /**
   * The worker's `finished`: keep the result; returns what the status should say (the greedy
   * policy's tour), which the action says once the result is saved for a reload.
   */
  function onFinished(msg) {
    if (msg.run !== run.id) return null;
    run.status = 'finished';
    if (run.preview) {
      // Drawn, and nothing more: the result stays the last full run's.
      say(`Preview: ${run.config.runs} of ${toConfig(session.state).runs} runs. Release the slider for all of them.`, true);
      return null;
    }
    const parsed = JSON.parse(msg.json);
    session.result = { json: msg.json, config: run.config, parsed, runId: run.id };
    const g = parsed.greedy;
    const greedy = gapText(g, { moves: true });
    const all = allRunsText(g, run.config.runs);
    session.statusAbout = run.key;
    return `Finished: ${run.config.runs} runs × ${run.config.episodes} episodes.${greedy ? ` ${greedy}` : ''}${all ? ` ${all}` : ''}`;
  }

  /** The worker's `config-error`: the core refused the config of Train or Step episode. */
  function onConfigError(msg) {
    if (run.status === 'running' || run.status === 'paused') run.status = 'idle';
    showRunError(`The core refused these settings: ${msg.message}`);
    say(`Could not start: ${msg.message}`, true);
    const { field } = focusFor(msg.error?.field);
    if (field) views.controls.focus(field);
  }

  /** The worker crashed: whatever was training is gone with it (the shown curves stay). */
  function onEngineLost() {
    // The merge of a split Train lives in the engine: the training goes with it.
    app.engine?.pool?.reset();
    if (run.status === 'running' || run.status === 'paused') run.status = 'lost';
    meter.hide();
  }

  return { train, pause, stepEpisode, reset, settingsChanged, onProgress, onFinished, onConfigError, onEngineLost };
}
