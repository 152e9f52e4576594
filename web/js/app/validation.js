// Whether the settings can be trained: the core's check of the whole config
// (it knows the cross-field rules), the shortest tour of a valid layout, and
// the one place that says why Train, Step episode or Run sweep cannot start.

import { FIELDS, toConfig } from './state.js';
import { LAYOUT_FIELDS, focusFor } from './core-fields.js';
import { say, showRunError } from './notices.js';

const $ = (id) => document.getElementById(id);

/** Work estimated to take longer than this asks first (issue: never a surprise hour). */
const LONG_RUN_SECONDS = 30;
/** The page's speed before it has measured its own: ~50 ns a step, slower than measured here. */
const DEFAULT_STEPS_PER_SECOND = 20e6;

/**
 * @param {object} app the page (main.js): session, views, engine and the other controllers
 */
export function createValidation(app) {
  const { session, views } = app;

  /** Ask the core to check the whole config; show its objection next to the control it concerns. */
  function requestValidation() {
    if (!app.engine.ready) return;
    const seq = ++session.seq.validate;
    app.engine.request({ type: 'validate', config: toConfig(session.state) }).then(
      (answer) => {
        if (seq !== session.seq.validate) return;
        const coreError = answer.error;
        session.coreError = coreError;
        session.warnings = { key: JSON.stringify(toConfig(session.state)), list: answer.warnings ?? [] };
        session.validated = session.warnings.key;
        // A layout problem (too large a Q-table, no free cell, …) shows next to
        // the layout editor; anything else under the settings.
        const layout = LAYOUT_FIELDS.includes(coreError?.field);
        const text = coreError ? `The core refuses these settings: ${coreError.message}` : '';
        $('layout-error').textContent = layout ? text : '';
        $('layout-error').hidden = !layout;
        $('core-error').textContent = layout ? '' : text;
        $('core-error').hidden = !coreError || layout;
        if (coreError) showOptimum(null);
        else requestOptimum(answer.optimumKey);
      },
      () => {},
    );
  }

  /**
   * Ask the core for the shortest tour of a valid layout (cheap: Held–Karp over at most the
   * Q-table limit), unless the one shown has the same `key` (the core's: what the tour depends on).
   */
  function requestOptimum(key) {
    const config = toConfig(session.state);
    if (session.optimum?.key === key) return showOptimum(session.optimum);
    const seq = ++session.seq.optimum;
    app.engine.request({ type: 'optimum', config }).then(
      (answer) => {
        if (seq !== session.seq.optimum) return;
        showOptimum(answer.optimum ? { key, ...answer.optimum } : null);
      },
      () => {},
    );
  }

  /** Draw (or clear) the shortest tour's reference line. */
  function showOptimum(opt) {
    session.optimum = opt;
    const perStep = opt && opt.optimal_steps > 0 ? opt.optimal_tour_length / opt.optimal_steps : null;
    views.charts.setReference(perStep, opt ? opt.optimal_tour_length : null);
    $('reference-label').textContent = perStep === null ? 'shortest tour: not known' : `shortest tour (${perStep.toFixed(3)} per step, ${opt.optimal_tour_length.toFixed(2)} in all)`;
  }

  /** Why Train cannot start now, as { message, field | focusId }, or null. */
  function configProblem() {
    const bad = views.controls.firstInvalid();
    if (bad) return { message: `Fix ${FIELDS[bad.name].label} first: ${bad.message}`, field: bad.name };
    const { coreError } = session;
    // A refused layout sends the keyboard to the layout editor, where the message is.
    if (coreError) return { message: `The core refuses these settings: ${coreError.message}`, ...focusFor(coreError.field) };
    return null;
  }

  /** Say why something cannot start, and focus the control to fix. */
  function refuse(problem) {
    showRunError(problem.message);
    say(problem.message, true);
    if (problem.field) views.controls.focus(problem.field);
    else if (problem.focusId) $(problem.focusId).focus();
  }

  /** Checks shared by Train, Step episode and Run sweep; false (having said why) when they cannot start. */
  function canStart() {
    if (!app.engine.ready) {
      refuse({ message: 'The training engine is still loading; try again in a moment.' });
      return false;
    }
    if (session.sweep.active) {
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

  /**
   * Before work estimated to take over LONG_RUN_SECONDS starts: say how long and ask. The
   * estimate is an upper bound (every episode to its step limit) at this machine's measured
   * speed in the page (or a conservative default before the first run).
   * @param {object} config
   * @param {number} [jobs] trainings of this size (a sweep's scale factors)
   * @param {number} [workers] how many train side by side
   * @param {{ ask?: boolean }} [options] ask: false never asks; long work is then not started
   *   and the status line says so (a retrain by itself must not pop a dialog at every move)
   * @returns {boolean} go ahead
   */
  function confirmLongRun(config, jobs = 1, workers = 1, { ask = true } = {}) {
    const steps = config.runs * config.episodes * config.max_steps * jobs;
    const perSecond = session.stepsPerSecond || DEFAULT_STEPS_PER_SECOND;
    const seconds = steps / (perSecond * workers);
    if (seconds <= LONG_RUN_SECONDS) return true;
    const time = seconds < 120 ? `${Math.round(seconds)} seconds` : seconds < 7200 ? `${Math.round(seconds / 60)} minutes` : `${(seconds / 3600).toFixed(1)} hours`;
    if (!ask) {
      say(`Not retrained by itself: it could take up to about ${time}. Press Train to start it.`, true);
      return false;
    }
    const ok = window.confirm(`This may take up to about ${time} (${config.runs} runs × ${config.episodes} episodes × up to ${config.max_steps} steps${jobs > 1 ? ` × ${jobs} scale factors` : ''}). Start it?`);
    if (!ok) say(`Not started: it could take up to about ${time}. Fewer runs or episodes make it quicker.`, true);
    return ok;
  }

  return { requestValidation, configProblem, refuse, canStart, confirmLongRun };
}
