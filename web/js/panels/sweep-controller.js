// Run sweep: trains every scale factor on a pool of workers (sweep-pool.js),
// has the engine assemble the sweep JSON, shows the paper's tables; Cancel
// stops the pool; Use optimum puts the sweep's best s in the settings.

import { toConfig } from '../app/state.js';
import { focusFor } from '../app/core-fields.js';
import { say, showRunError } from '../app/notices.js';
import { SweepPool, sweepWorkerCount } from '../app/sweep-pool.js';
import { showSweepPick } from '../app/sweep-pick.js';

const $ = (id) => document.getElementById(id);

/** Tries at assembling one finished sweep (a crash each time is the assembly's own fault). */
const MAX_ASSEMBLIES = 3;

/** @param {object} app the page (main.js); app.engine.pool lends the sweep its workers */
export function createSweepController(app) {
  const { session, views } = app;
  const { sweep } = session;

  /** Run a sweep of the settings; resolves once it has started or was refused (the lesson's Do it waits on that). */
  async function runSweep() {
    const { controls } = views;
    await controls.settled();
    if (controls.invalid.has('scales')) return app.validation.refuse({ message: `Fix Scales first: ${controls.invalid.get('scales')}`, field: 'scales' });
    if (!app.validation.canStart()) return;
    // The core checks the plan (its limits, its field names) before any work starts.
    const plan = await app.core.planSweep(session.state.scales).catch((e) => ({ error: { field: null, message: e.message } }));
    if (plan.error) return app.validation.refuse({ message: `The core refuses this sweep: ${plan.error.message}`, ...focusFor(plan.error.field) });
    if (sweep.active) return; // a second press while the plan was checked
    if (!app.validation.confirmLongRun(toConfig(session.state), plan.scales.length, sweepWorkerCount(plan.scales.length))) return;
    // A sweep pauses the training, as before: the pool wants the cores.
    if (session.run.status === 'running') {
      app.engine.pool.pause();
      session.run.status = 'paused';
    }
    const { scales } = plan;
    const config = toConfig(session.state);
    const workers = sweepWorkerCount(scales.length);
    sweep.workers = workers;
    const active = { scales, config, workers, pool: null };
    sweep.active = active;
    active.pool = new SweepPool(app.engine.pool, config, scales, workers, {
      onProgress(fraction, done) {
        if (sweep.active !== active) return;
        $('sweep-progress').value = fraction;
        say(`Sweep: ${done} of ${scales.length} scale factors done (${workers} worker${workers === 1 ? '' : 's'}), ${Math.round(fraction * 100)}% done`);
      },
      onDone(reports) {
        if (sweep.active !== active) return;
        // The finished scale factors are kept until the sweep is assembled, so a crash
        // of the engine meanwhile costs a retry, not the work.
        active.reports = reports;
        assemble(active);
      },
      onError(message) {
        if (sweep.active === active) sweepFailed(message);
        app.store.changed();
      },
    });
    sweep.pool = active.pool;
    $('sweep-progress').value = 0;
    say(`Sweep: starting ${scales.length} scale factors on ${workers} worker${workers === 1 ? '' : 's'}…`, true);
  }

  /** One worker (the page's engine) builds the sweep JSON from the per-scale results. */
  function assemble(active) {
    active.assemblies = (active.assemblies ?? 0) + 1;
    app.engine.request({ type: 'assemble', config: active.config, reports: active.reports }).then(
      (answer) => { if (sweep.active === active) app.actions.sweepDone(answer.json); else app.store.changed(); },
      (e) => {
        if (sweep.active !== active) return;
        // A restart rejects the request; the engine's next `ready` calls assembleAgain.
        if (e.restarted && active.assemblies < MAX_ASSEMBLIES) {
          say(`The engine restarted while assembling the sweep; its ${active.reports.length} finished scale factors are kept and it is assembled again.`, true);
        } else sweepFailed(e.message);
        app.store.changed();
      },
    );
  }

  /** After an engine restart: assemble a sweep whose scale factors had all finished. */
  function assembleAgain() {
    const active = sweep.active;
    if (active?.reports) assemble(active);
  }

  /** Stop every sweep worker and forget the sweep (none running: nothing to do). */
  function cancelSweep() {
    sweep.active?.pool?.stop();
    sweep.active = null;
    $('sweep-progress').value = 0;
  }

  function sweepFailed(message) {
    cancelSweep();
    showRunError(`The sweep failed: ${message}`);
    say(`The sweep failed: ${message}`, true);
  }

  /** The assembled sweep is the last one; returns what the status should say (its picks). */
  function onSweepDone(json) {
    sweep.active = null;
    sweep.last = { json, parsed: JSON.parse(json) };
    $('sweep-progress').value = 1;
    views.sweep.show(sweep.last.parsed);
    showSweepPick(app, sweep.last);
    const { optimum_scale: fig8, balanced_scale: balanced } = sweep.last.parsed;
    const pick = (name, s) => (Number.isFinite(s) ? `${name} s = ${s.toFixed(2)}` : null);
    const picks = [pick('Fig. 8 rule', fig8), pick('balanced rule', balanced)].filter(Boolean);
    return picks.length ? `Sweep finished: ${picks.join('; ')}.` : 'Sweep finished.';
  }

  /** Cancel: the user stops the sweep in progress. */
  function cancel() {
    if (!sweep.active) return say('No sweep is running.', true);
    cancelSweep();
    say('Sweep cancelled.', true);
  }

  /**
   * Put a pick of the last sweep in the settings' s; false when there is none (the action then
   * shows it and retrains, as for any change).
   */
  function pickScale(key, name) {
    const s = sweep.last?.parsed[key];
    if (!Number.isFinite(s)) {
      say('Run a sweep first.', true);
      return false;
    }
    session.state.scale = s;
    say(`Scale factor s set to the ${name}, ${s}.`, true);
    return true;
  }

  $('run-sweep').addEventListener('click', () => app.actions.sweep());
  $('cancel-sweep').addEventListener('click', () => app.actions.cancelSweep());
  $('use-optimum').addEventListener('click', () => app.actions.usePick('optimum_scale', 'Fig. 8 pick'));
  $('use-balanced').addEventListener('click', () => app.actions.usePick('balanced_scale', 'balanced pick'));

  return { run: runSweep, cancel, cancelSweep, assembleAgain, pickScale, onSweepDone };
}
