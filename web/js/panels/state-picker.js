// Pick a state: which free cells are clean and where the arm is, so that Show
// Q-values draws Q(S,·) of any state (the core's row() of the run as trained
// so far, or of the loaded table; inspector.js asks the worker). One toggle
// button per cell and an arm select work from the keyboard; on the table
// picture a click on a free cell does the same and shift+click puts the arm
// there. "Live state" goes back to the state being stepped. The picked state
// lives in `session.inspect.pick` ({state, arm}, the core's state text).

import { say } from '../app/notices.js';
import { RULES } from '../app/state.js';
import { cellName } from '../views/update-text.js';

const $ = (id) => document.getElementById(id);

const CANVAS_LABEL = {
  picking: 'The table grid, showing the picked state. Click a free cell to mark it clean or not clean; shift+click puts the arm over a cell (the Pick a state buttons and the Arm over list do the same from the keyboard).',
};

/** `state` with cell `g`'s clean bit flipped (an object cell stays `-`). */
export function flipClean(state, g) {
  const c = state[g];
  if (c !== '0' && c !== '1') return state;
  return `${state.slice(0, g)}${c === '1' ? '0' : '1'}${state.slice(g + 1)}`;
}

/**
 * Why `arm` cannot be the picked arm's cell of `state` (a whole cell number of the table, or
 * null: not moved yet), as one line; null when it can.
 * @param {string} state
 * @param {any} arm
 * @param {any} [given] what was given, as given (the arm list's text)
 */
export function armProblem(state, arm, given = arm) {
  if (arm === null || (Number.isInteger(arm) && arm >= 0 && arm < state.length)) return null;
  const shown = typeof given === 'string' ? given : JSON.stringify(given) ?? String(given);
  return `Arm over: ${shown.slice(0, 40)} is not a cell of this table (a whole number from 0 to ${state.length - 1}, or not moved yet)`;
}

/** @param {object} app the page (main.js) */
export function createStatePicker(app) {
  const ins = app.session.inspect;
  const canvas = $('table-canvas');
  const plainLabel = canvas.getAttribute('aria-label');
  /** The layout the buttons were built for (the state text with its bits zeroed), and its columns. */
  let built = '';
  /** Whether the sync last ticked Pick a state, and the arm it last put in the Arm over list. */
  let shownTicked = false;
  let shownArm = null;

  /** Picking is on (the checkbox). */
  const active = () => $('pick-state').checked;

  /** Edit the picked state and redraw (ignored when nothing is picked). */
  const edit = (change) => app.actions.editPick(change);

  function toggleClean(g) {
    if (ins.pick?.state[g] === '-') {
      say(`${cellName(g)} holds an object: it is never clean. Shift+click (or Arm over) puts the arm there.`, true);
      return;
    }
    edit((p) => { p.state = flipClean(p.state, g); });
  }

  function putArm(g) {
    edit((p) => { p.arm = g; });
  }

  /** Build the buttons and the arm's options for a layout (`state`'s objects, `cols` wide). */
  function build(state, cols) {
    const buttons = [...state].map((c, g) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.className = 'cell-toggle pick-cell';
      b.dataset.cell = String(g);
      if (c === '-') {
        b.disabled = true;
        b.classList.add('pick-object');
        b.textContent = cellName(g);
        b.setAttribute('aria-label', `${cellName(g)} object (never clean)`);
      } else {
        b.setAttribute('aria-label', `${cellName(g)} clean`);
        const mark = document.createElement('span');
        mark.className = 'pick-mark';
        mark.setAttribute('aria-hidden', 'true');
        b.append(cellName(g), mark);
        b.addEventListener('click', () => toggleClean(g));
      }
      return b;
    });
    const cells = $('pick-cells');
    cells.style.gridTemplateColumns = `repeat(${cols}, var(--cell, 2.4rem))`;
    cells.replaceChildren(...buttons);
    const arm = $('pick-arm');
    arm.replaceChildren(new Option('not moved yet', ''), ...[...state].map((c, g) => new Option(c === '-' ? `${cellName(g)} (object)` : cellName(g), String(g))));
  }

  /**
   * A view of the store (derived-views.js): the picker for the picked state, over the layout
   * the inspector shows (`inspect.shownLayout`: its state text, columns and rule), or hidden.
   */
  function sync() {
    const { pick, shownLayout } = ins;
    const on = Boolean(pick && shownLayout);
    $('state-picker').hidden = !on;
    // Ticked while a pick is asked for and not answered yet, too. Written only when that
    // changes: a redraw between the user's click and its change event must not undo the click.
    const ticked = on || Boolean(ins.picking);
    if (ticked !== shownTicked) $('pick-state').checked = ticked;
    shownTicked = ticked;
    if (!on) {
      canvas.setAttribute('aria-label', plainLabel);
      return;
    }
    const { cols, algorithm } = shownLayout;
    canvas.setAttribute('aria-label', CANVAS_LABEL.picking);
    const key = `${pick.state.replace(/1/g, '0')}/${cols}`;
    if (key !== built) {
      build(pick.state, cols);
      built = key;
      shownArm = null;
    }
    for (const b of $('pick-cells').children) {
      const g = Number(b.dataset.cell);
      b.classList.toggle('has-arm', pick.arm === g);
      if (b.disabled) continue;
      const clean = pick.state[g] === '1';
      b.setAttribute('aria-pressed', String(clean));
      b.lastChild.textContent = clean ? ' ✓' : '';
    }
    // A form control is written only when the picked arm changed, never between a key press
    // in the list and the change it makes (a redraw runs after every event).
    const arm = pick.arm === null ? '' : String(pick.arm);
    if (arm !== shownArm) $('pick-arm').value = arm;
    shownArm = arm;
    // Whether the rule's states hold the arm's cell is the rule's own fact (the core's schema).
    $('h-pick-arm').textContent = RULES[algorithm]?.positioned
      ? `The ${algorithm} rule learns a row for each arm cell, so where the arm is changes the values.`
      : `The ${algorithm} rule learns one row per state, whatever the arm’s cell: the arm moves only in the pictures.`;
  }

  /** A click on the table picture while picking: a free cell flips, shift+click moves the arm. */
  function cellClicked(g, shift) {
    if (shift) putArm(g);
    else toggleClean(g);
  }

  $('pick-state').addEventListener('change', () => app.actions.pickState($('pick-state').checked));
  $('pick-live').addEventListener('click', () => {
    app.actions.pickState(false);
    $('pick-state').focus();
  });
  $('pick-arm').addEventListener('change', () => {
    const v = $('pick-arm').value;
    const arm = v === '' ? null : Number(v);
    const problem = ins.pick && armProblem(ins.pick.state, arm, v);
    if (problem) {
      // Refused where it is picked: the arm stays where it was.
      say(`${problem}; the arm stays ${ins.pick.arm === null ? 'not moved yet' : `over ${cellName(ins.pick.arm)}`}.`, true);
      $('pick-arm').value = ins.pick.arm === null ? '' : String(ins.pick.arm);
      return;
    }
    edit((p) => { p.arm = arm; });
  });

  return { active, sync, cellClicked };
}
