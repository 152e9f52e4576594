// Inside the learner: one run of the settings trained move by move in the
// engine worker (worker-inspect.js), with Step move, Back, To end of episode,
// Finish this run, the run picker, Show Q-values, Show greedy tour, a picked
// state (state-picker.js) and the keyboard shortcuts. Requests go one after
// another (a held key queues moves in order); each answer is drawn by
// inspector-view.js. The picture shows the inspected run or, once one is
// loaded (q-file.js), a loaded Q-table (`session.inspect.source`).

import { RULES, toConfig } from '../app/state.js';
import { say } from '../app/notices.js';
import { download } from './export.js';
import { drawShown, shownState, stateWords, titleOf, tourText, writeUpdate } from '../views/inspector-view.js';
import { startState } from '../views/layout.js';
import { armProblem } from './state-picker.js';

const $ = (id) => document.getElementById(id);

/** Keys of the inspector; ignored while typing in a text box or with a modifier. */
const KEYS = { m: 'move', b: 'back', e: 'episode' };
/** Keys that flip a checkbox of the inspector. */
const TOGGLES = { q: 'show-q', t: 'show-tour' };

/** The table picture's caption while the inspector draws on it (the episodes' caption comes back after). */
const NOTE = {
  state: 'Inside the learner: brown cells are not clean in the state shown, green ones clean, grey ones hold an object. The sponge is where the arm is; a blue arrow and frame mark the move just made.',
  values: ' With Q-values on, each cell’s colour and number are Q(S,a) (legend below).',
  tour: ' The dark arrows with numbered badges are the greedy tour (explained below).',
};

/** Two states' texts have one layout (the same length, objects on the same cells). */
const sameLayout = (a, b) => a.length === b.length && [...a].every((c, g) => (c === '-') === (b[g] === '-'));

/**
 * The run picked in Run to inspect (0-based, as the core counts), clamped to the settings' runs.
 * @param {object} session the page's session
 */
export function pickedRun(session) {
  const runs = Number(session.state.runs) || 1;
  const n = Math.round(Number($('f-inspect-run').value) || 1);
  return Math.min(Math.max(n, 1), runs) - 1;
}

/** @param {object} app the page (main.js) */
export function createInspector(app) {
  const { session, views } = app;
  const ins = session.inspect;
  const episodeNote = $('table-note').textContent;

  /** Queue `fn` after the requests before it; errors are said, never thrown. */
  function queue(fn) {
    ins.queue = ins.queue.then(fn).catch((e) => say(`Inspector: ${e.message}`, true));
    return ins.queue;
  }

  /** An inspector for the settings and the picked run (a new one when either changed). */
  async function ensure(quiet = false) {
    const config = toConfig(session.state);
    const run = pickedRun(session);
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

  /** The loaded table fits the page's table layout (else its values cannot go on the picture). */
  const loadedFits = () => Boolean(ins.loaded) && ins.loaded.start === startState(toConfig(session.state));

  /** Something to show: the loaded table when it is the source (and fits), else the inspected run. */
  async function ensureSource() {
    if (ins.source === 'loaded' && loadedFits()) return true;
    ins.source = 'run';
    return ensure();
  }

  /**
   * The source's own state (before any picked one): what it shows, its caption, its greedy
   * tour and its config.
   */
  function base() {
    const l = ins.loaded;
    if (ins.source === 'loaded' && l) {
      return {
        shown: { state: l.start, arm: null, chosen: null, values: l.row, after: null },
        title: `Loaded Q-table ${l.name}: Q at the start state`,
        prefix: `Loaded Q-table ${l.name}`,
        config: l.config,
        tour: l.play.tour,
        whose: `the loaded table ${l.name}`,
      };
    }
    const { answer } = ins;
    const p = answer.position;
    return {
      shown: shownState(answer),
      title: titleOf(answer, ins.run),
      prefix: `Inspector, run ${ins.run + 1} after ${p.moves} move${p.moves === 1 ? '' : 's'}`,
      config: ins.config,
      tour: answer.greedy,
      whose: `run ${ins.run + 1} as trained so far (${p.moves} move${p.moves === 1 ? '' : 's'})`,
    };
  }

  /** Draw the current source (the picture, the update, the greedy tour and summary); call it queued. */
  async function render() {
    if (ins.source === 'loaded' ? !ins.loaded : !ins.answer) return;
    const b = base();
    let { shown, title } = b;
    // A picked state that no longer fits the layout (another table) starts again from the shown one.
    if (ins.pick && !sameLayout(ins.pick.state, b.shown.state)) ins.pick = { state: b.shown.state, arm: b.shown.arm };
    if (ins.pick && armProblem(ins.pick.state, ins.pick.arm)) {
      // A picked arm that is no cell (set from outside the picker) is never sent to the core.
      say(`Inspector: ${armProblem(ins.pick.state, ins.pick.arm)}; the arm is taken back to not moved yet.`, true);
      ins.pick.arm = null;
    }
    if (!ins.pick) ins.pickedRow = null;
    if (ins.pick) {
      const { state, arm } = ins.pick;
      const answer = await app.engine.request({ type: 'inspect-row', state, arm, loaded: ins.source === 'loaded' });
      if (answer.error) return say(`Inspector: ${answer.error.message}`, true);
      // Kept for the lesson's facts (lesson-panel.js): the picked state's row, as drawn.
      ins.pickedRow = { state, arm, row: answer.row };
      shown = { state, arm, chosen: null, values: answer.row, after: null };
      // A row still all zeros is worth saying: every cell ties, nothing has been learned there.
      const untouched = answer.row.every((v) => v === 0) ? ' (every value still 0: nothing learned for this state yet)' : '';
      title = `${b.prefix}: picked state S with ${stateWords(state, arm)}${untouched}`;
    }
    ins.active = true;
    views.animator.clear();
    const [, cols] = b.config.grid.split('x').map(Number);
    // A fixed start cell (badge 0); none, or "stay" (the greedy episode then starts free), has no badge.
    const start = Number.isInteger(b.config.start) ? b.config.start : null;
    // The greedy tour starts at the start state: over a picked state its path would read as
    // that state's, so it is only drawn over the source's own state.
    const tourAsked = $('show-tour').checked;
    const showTour = tourAsked && !ins.pick;
    const tour = showTour ? { sequence: b.tour.sequence, start } : null;
    drawShown(views, shown, { showQ: $('show-q').checked, cols, title, tour });
    $('table-note').textContent = NOTE.state + ($('show-q').checked ? NOTE.values : '') + (tour ? NOTE.tour : '');
    $('tour-text').hidden = !tourAsked;
    const objects = new Set([...b.shown.state].flatMap((c, g) => (c === '-' ? [g] : [])));
    const notOverPick = 'The greedy tour starts at the start state, so it is not drawn over a picked state: untick Pick a state to see it.';
    $('tour-text').textContent = showTour ? tourText(b.tour, { whose: b.whose, start, objects }) : tourAsked ? notOverPick : '';
    if (ins.source === 'run') writeUpdate(ins.answer, ins.config, RULES[ins.config.algorithm]);
    else $('update-panel').hidden = true;
    // The state picker's buttons follow this layout (a view of the store: state-picker.js).
    ins.shownLayout = { state: b.shown.state, cols, algorithm: b.config.algorithm };
  }

  /** Queue a redraw of what is shown (a picked state edited, a checkbox flipped). */
  function redraw() {
    return queue(render);
  }

  /** One inspector step now (inside a queued request): 'move', 'back', 'episode' or 'finish'. */
  async function stepNow(op) {
    if (!(await ensure())) return;
    ins.source = 'run';
    if (op === 'back' && !ins.answer.record) return say('Nothing to take back: this is the run’s start.', true);
    const answer = await app.engine.request({ type: 'inspect-step', op });
    if (answer.error) return say(`Inspector: ${answer.error.message}`, true);
    ins.answer = answer;
    if (answer.done === null && op === 'move') say('This run is trained to the end: Back steps through its last moves.', true);
    else if (answer.done === null && op === 'back') say('Nothing more to take back.', true);
    else if (op === 'episode' && answer.done) say(`Episode done: ${answer.done.terminated ? 'the table is clean' : 'the step limit ended it'} after ${answer.done.steps} moves, distance ${answer.done.distance.toFixed(2)}.`, true);
    else if (op === 'finish') say(`Run ${ins.run + 1} trained to the end (${answer.position.episodes} episodes).`, true);
    await render();
  }

  /** Queue one inspector step (buttons and keys). */
  function step(op) {
    if (!app.validation.canStart()) return Promise.resolve();
    return queue(() => stepNow(op));
  }

  /** Show the inspected state (Show Q-values or the tour on, or a change of run). */
  function showNow() {
    if (!app.validation.canStart()) return Promise.resolve();
    return queue(async () => {
      if (await ensureSource()) await render();
    });
  }

  /**
   * Pick a state (on: starting from the state shown) or go back to the live one (off).
   * @param {boolean} on
   */
  function setPicking(on) {
    ins.picking = on;
    if (!on) {
      ins.pick = null;
      return ins.active ? redraw() : Promise.resolve();
    }
    if (!app.validation.canStart()) {
      ins.picking = false;
      return Promise.resolve();
    }
    return queue(async () => {
      if (!(await ensureSource())) {
        ins.picking = false;
        return;
      }
      const { shown } = base();
      ins.pick ??= { state: shown.state, arm: shown.arm };
      await render();
    });
  }

  /** Change the picked state (`change` edits `{state, arm}`) and show it; nothing picked: nothing to do. */
  function editPick(change) {
    if (!ins.pick) return Promise.resolve();
    change(ins.pick);
    return redraw();
  }

  /** Save the inspected run's Q-table as a file, trained to its end first (the CLI saves a trained run). */
  function saveQ() {
    if (!app.validation.canStart()) return Promise.resolve();
    return queue(async () => {
      if (!(await ensure())) return;
      if (!ins.answer.position.finished) await stepNow('finish');
      const { text } = await app.engine.request({ type: 'save-q' });
      const name = `qsd-q-table-run${ins.run + 1}.json`;
      ins.savedText = text;
      download(name, text, 'application/json');
      say(`Saved run ${ins.run + 1}’s Q-table as ${name} (qsd train --save-q ${name} --run ${ins.run}).`, true);
    });
  }

  const { actions } = app;
  $('step-move').addEventListener('click', () => actions.inspectStep('move'));
  $('step-back').addEventListener('click', () => actions.inspectStep('back'));
  $('step-to-end').addEventListener('click', () => actions.inspectStep('episode'));
  $('finish-run').addEventListener('click', () => actions.inspectStep('finish'));
  for (const id of ['show-q', 'show-tour']) {
    $(id).addEventListener('change', () => {
      if ($(id).checked) actions.inspectShow();
      else if (ins.active) actions.inspectRedraw();
    });
  }
  $('f-inspect-run').addEventListener('change', () => {
    $('f-inspect-run').value = String(pickedRun(session) + 1);
    if (ins.active) {
      ins.source = 'run';
      actions.inspectShow();
    }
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
      actions.inspectStep(KEYS[key]);
    } else if (TOGGLES[key]) {
      e.preventDefault();
      $(TOGGLES[key]).click();
    }
  });

  /** Another picture took the table (an episode is animated): the inspector lets go of it. */
  function release() {
    if (!ins.active) return;
    ins.active = false;
    views.table.setInspect(null);
    $('q-legend').hidden = true;
    $('tour-text').hidden = true;
    $('table-note').textContent = episodeNote;
  }

  /** The settings changed: the inspected run is another one now (drawn afresh if Q-values are shown). */
  function settingsChanged() {
    if (ins.source === 'loaded' && !loadedFits()) {
      // Another layout: the loaded table's values no longer fit the picture.
      ins.source = 'run';
      release();
    }
    const key = `${JSON.stringify(toConfig(session.state))}#${pickedRun(session)}`;
    if (!ins.answer || ins.key === key) return;
    ins.answer = null;
    ins.key = '';
    ins.source = 'run';
    release();
    $('update-panel').hidden = true;
    if ($('show-q').checked || $('show-tour').checked || ins.pick) {
      queue(async () => {
        if (await ensure(true)) await render();
      });
    }
  }

  return { step, settingsChanged, showNow, setPicking, editPick, saveQ, release, redraw };
}
