// A lesson step's "Do it": set the step's settings (through the core's rule, as a link
// would) and run what it asks, in order, each action waiting until the page has done it
// (a training finished, a sweep assembled, the inspector's answer drawn).

import { FIELDS, defaultsFor, fieldOfUrl, formatField, serialiseHash } from '../app/state.js';

const $ = (id) => document.getElementById(id);

/** Resolves once `done()` is true (checked every 50 ms), or after `ms`. */
function until(done, ms = 120_000) {
  return new Promise((resolve) => {
    const start = performance.now();
    const tick = () => (done() || performance.now() - start > ms ? resolve() : setTimeout(tick, 50));
    tick();
  });
}

/** Tick an inspector checkbox (its change handler shows what it asks). */
function tick(id) {
  if (!$(id).checked) $(id).click();
}

/**
 * Run a step's settings and actions.
 * @param {object} app the page (main.js)
 * @param {{ settings: object, do: string[], pick: object|null }} step
 * @returns {Promise<boolean>} false when an action was refused (the page says why)
 */
export async function runStep(app, step) {
  const { session } = app;

  /** Set the step's settings without retraining by itself. */
  async function apply() {
    const params = new URLSearchParams(serialiseHash(session.state));
    // A step that names a preset loads that preset's values where the link has the old
    // preset's (every link states them, and they would win over the new preset field by
    // field); a value the teacher changed stays.
    if (Object.hasOwn(step.settings, 'preset')) {
      const defaults = defaultsFor(session.state.preset);
      for (const key of [...params.keys()]) {
        const name = fieldOfUrl(key);
        if (!(FIELDS[name]?.config || name === 'scales') || name === 'preset') continue;
        const own = name === 'scales' ? session.state.scales === defaults.scales : formatField(name, session.state[name]) === formatField(name, defaults[name]);
        if (own) params.delete(key);
      }
    }
    for (const [k, v] of Object.entries(step.settings)) params.set(k, String(v));
    clearTimeout(session.retrainTimer);
    session.retrainTimer = 0;
    // The rest of the link is the page's own (valid): a warning is about the lesson's settings.
    // The inspector follows the settings (a new run to inspect when they changed); the run does not.
    await app.actions.lessonSettings(params.toString().replace(/%2C/gi, ','));
  }

  let applied = false;
  for (const action of step.do) {
    if (action === 'keep') {
      if (session.run.curves) $('keep').click();
      continue;
    }
    if (!applied) {
      applied = true;
      await apply();
    }
    if (action === 'train') {
      const before = session.run.id;
      $('train').click();
      // Train decides at once once the controls have settled (a refusal, a declined long-run
      // confirm, or a start): after that and one task, a run that has not started never will.
      await app.views.controls.settled();
      await new Promise((resolve) => setTimeout(resolve, 0));
      if (session.run.id === before && session.run.status !== 'running') return false;
      await until(() => session.run.id !== before && session.run.status !== 'running');
    } else if (action === 'sweep') {
      const before = session.sweep.last;
      // Its plan is the core's (a worker request): wait for that decision, not a clock.
      await app.actions.sweep();
      if (!session.sweep.active) return false;
      await until(() => !session.sweep.active && session.sweep.last !== before, 600_000);
    } else if (action === 'show-greedy') $('show-greedy').click();
    else if (action === 'show-optimum') $('show-optimum').click();
    else if (action === 'show-q') tick('show-q');
    else if (action === 'show-tour') tick('show-tour');
    else if (action === 'step-move') await app.actions.inspectStep('move');
    else if (action === 'step-episode') await app.actions.inspectStep('episode');
    else if (action === 'finish-run') await app.actions.inspectStep('finish');
    else if (action === 'pick-state') {
      await app.actions.pickState(true);
      await app.actions.editPick((p) => Object.assign(p, { state: step.pick.state, arm: step.pick.arm ?? null }));
    } else if (action === 'live-state') {
      await app.actions.pickState(false);
    }
    // What the inspector was asked is queued: the step is done once its answers are drawn.
    await session.inspect.queue;
  }
  if (!applied) await apply();
  await session.inspect.queue;
  return true;
}
