// Inside the learner: one run of the settings trained move by move in the
// engine worker (worker-inspect.js), with Step move, Back, To end of episode,
// Finish this run, the run picker, Show Q-values and the keyboard shortcuts.
// Requests go one after another (a held key queues moves in order); each
// answer is drawn by inspector-view.js.

import { toConfig } from './state.js';
import { say } from './notices.js';
import { drawShown, shownState, titleOf, writeUpdate } from './inspector-view.js';

const $ = (id) => document.getElementById(id);

/** Keys of the inspector; ignored while typing in a text box or with a modifier. */
const KEYS = { m: 'move', b: 'back', e: 'episode' };

/** @param {object} app the page (main.js) */
export function createInspector(app) {
  const { session, views } = app;
  const ins = session.inspect;

  /** The run picked (0-based, as the core counts), clamped to the settings' runs. */
  function pickedRun() {
    const runs = Number(session.state.runs) || 1;
    const n = Math.round(Number($('f-inspect-run').value) || 1);
    return Math.min(Math.max(n, 1), runs) - 1;
  }

  /** Queue `fn` after the requests before it; errors are said, never thrown. */
  function queue(fn) {
    ins.queue = ins.queue.then(fn).catch((e) => say(`Inspector: ${e.message}`, true));
    return ins.queue;
  }

  /** An inspector for the settings and the picked run (a new one when either changed). */
  async function ensure(quiet = false) {
    const config = toConfig(session.state);
    const run = pickedRun();
    const key = `${JSON.stringify(config)}#${run}`;
    if (ins.key === key && ins.answer) return true;
    const answer = await app.engine.request({ type: 'inspect', config, run });
    if (answer.error) {
      ins.key = '';
      // Quiet after a settings change: the settings' own messages say what is wrong.
      if (!quiet) say(`The inspector could not start: ${answer.error.message}`, true);
      return false;
    }
    Object.assign(ins, { key, config, run, answer });
    return true;
  }

  /** Draw the current answer (the picture, the update, the greedy summary). */
  function render() {
    const { answer } = ins;
    if (!answer) return;
    ins.active = true;
    views.animator.clear();
    const shown = shownState(answer);
    const title = titleOf(answer, ins.run);
    const [, cols] = ins.config.grid.split('x').map(Number);
    drawShown(views, shown, { showQ: $('show-q').checked, cols, title });
    writeUpdate(answer, ins.config);
    app.greedySummary.update();
    app.buttons.update();
  }

  /** One inspector step now (inside a queued request): 'move', 'back', 'episode' or 'finish'. */
  async function stepNow(op) {
    if (!(await ensure())) return;
    if (op === 'back' && !ins.answer.record) return say('Nothing to take back: this is the run’s start.', true);
    const answer = await app.engine.request({ type: 'inspect-step', op });
    if (answer.error) return say(`Inspector: ${answer.error.message}`, true);
    ins.answer = answer;
    if (answer.done === null && op === 'move') say('This run is trained to the end: Back steps through its last moves.', true);
    else if (answer.done === null && op === 'back') say('Nothing more to take back.', true);
    else if (op === 'episode' && answer.done) say(`Episode done: ${answer.done.terminated ? 'the table is clean' : 'the step limit ended it'} after ${answer.done.steps} moves, distance ${answer.done.distance.toFixed(2)}.`, true);
    else if (op === 'finish') say(`Run ${ins.run + 1} trained to the end (${answer.position.episodes} episodes).`, true);
    render();
  }

  /** Queue one inspector step (buttons and keys). */
  function step(op) {
    if (!app.validation.canStart()) return Promise.resolve();
    return queue(() => stepNow(op));
  }

  /** Show the inspected state (Show Q-values on, or a change of run). */
  function showNow() {
    if (!app.validation.canStart()) return Promise.resolve();
    return queue(async () => {
      if (await ensure()) render();
    });
  }

  $('step-move').addEventListener('click', () => step('move'));
  $('step-back').addEventListener('click', () => step('back'));
  $('step-to-end').addEventListener('click', () => step('episode'));
  $('finish-run').addEventListener('click', () => step('finish'));
  $('show-q').addEventListener('change', () => {
    if ($('show-q').checked) showNow();
    else if (ins.active) render();
  });
  $('f-inspect-run').addEventListener('change', () => {
    $('f-inspect-run').value = String(pickedRun() + 1);
    if (ins.active) showNow();
    else app.greedySummary.update();
  });

  document.addEventListener('keydown', (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey || e.defaultPrevented) return;
    const t = e.target;
    const typing = t instanceof HTMLTextAreaElement || t instanceof HTMLSelectElement || t.isContentEditable
      || (t instanceof HTMLInputElement && !['checkbox', 'radio', 'button', 'range'].includes(t.type));
    if (typing) return;
    const key = e.key.toLowerCase();
    if (KEYS[key]) {
      e.preventDefault();
      step(KEYS[key]);
    } else if (key === 'q') {
      e.preventDefault();
      $('show-q').click();
    }
  });

  /** Another picture took the table (an episode is animated): the inspector lets go of it. */
  function release() {
    if (!ins.active) return;
    ins.active = false;
    views.table.setInspect(null);
    $('q-legend').hidden = true;
  }

  /** The settings changed: the inspected run is another one now (drawn afresh if Q-values are shown). */
  function settingsChanged() {
    const key = `${JSON.stringify(toConfig(session.state))}#${pickedRun()}`;
    if (!ins.answer || ins.key === key) return;
    ins.answer = null;
    ins.key = '';
    release();
    $('update-panel').hidden = true;
    if ($('show-q').checked) {
      queue(async () => {
        if (await ensure(true)) render();
      });
    }
  }

  return { step, stepNow, settingsChanged, showNow, release, ensure, pickedRun, queue, render };
}
