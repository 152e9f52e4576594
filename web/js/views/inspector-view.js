// Draws one answer of the worker's inspector (worker-inspect.js) on the page:
// the table picture (state S, the chosen cell, Q(S,·) when shown), the arm on
// the chosen cell, the update written out (update-text.js), the Q-values'
// legend, the same values as a table for screen readers, and the greedy tour
// in words. Pure view: it reads what it is given and keeps nothing.

import { greedyCells, LEGEND_GRADIENT, scaleOf } from './q-values.js';
import { cellName, q3, updateText } from './update-text.js';

const $ = (id) => document.getElementById(id);

/** The cells `1` in a state's text (the clean ones). */
const cleanCells = (state) => [...state].flatMap((c, g) => (c === '1' ? [g] : []));

/**
 * What the picture shows for an answer: the latest move's state and the row its choice was
 * made from (the row after the update with the chosen cell's value before it), or, before
 * any move, the state the next move starts from.
 * @param {object} answer an `inspected` answer ({ record, row, next, position })
 */
export function shownState(answer) {
  const r = answer.record;
  if (r) {
    const values = answer.row.slice();
    values[r.action] = r.q_before;
    return { state: r.state, arm: r.arm ?? null, chosen: r.action, values, after: r.q_after };
  }
  const p = answer.position;
  return { state: p.state, arm: p.arm ?? null, chosen: null, values: answer.next, after: null };
}

/** The state in words: "G1 and G3 clean, the arm over G2". */
export function stateWords(state, arm) {
  const clean = cleanCells(state).map(cellName);
  const where = arm === null ? 'the arm not moved yet' : `the arm over ${cellName(arm)}`;
  return `${clean.length ? `${clean.join(', ')} clean` : 'no cell clean yet'}, ${where}`;
}

/**
 * Write the Q-values into the screen readers' table: one row per table row, each cell
 * "G3: 0.412 (highest)" with its state.
 */
function fillTable(shown, cols, caption) {
  $('q-table-caption').textContent = caption;
  const greedy = new Set(greedyCells(shown.values));
  const body = $('q-table-body');
  body.replaceChildren();
  for (let r = 0; r * cols < shown.values.length; r++) {
    const tr = document.createElement('tr');
    for (let c = 0; c < cols; c++) {
      const g = r * cols + c;
      const td = document.createElement('td');
      const kind = shown.state[g] === '-' ? 'object' : shown.state[g] === '1' ? 'clean' : 'not clean';
      const marks = [greedy.has(g) ? 'highest' : '', g === shown.chosen ? `chosen, after the update ${q3(shown.after)}` : ''].filter(Boolean);
      td.textContent = `${cellName(g)} (${kind}): ${q3(shown.values[g])}${marks.length ? ` (${marks.join('; ')})` : ''}`;
      tr.append(td);
    }
    body.append(tr);
  }
}

/**
 * Show `shown` ({state, arm, chosen, values, after}) on the picture and in the table.
 * @param {object} views the page's views (table, arm)
 * @param {object} shown
 * @param {{ showQ: boolean, cols: number, title: string, tour?: {sequence: number[], start: number|null}|null }} o
 *   `tour`: the greedy tour to draw as a numbered path (null: none)
 */
export function drawShown(views, shown, { showQ, cols, title, tour = null }) {
  views.table.setInspect({ ...shown, values: showQ ? shown.values : null, tour });
  const clean = cleanCells(shown.state);
  const to = shown.chosen ?? shown.arm;
  const sequence = to === null ? clean : [...clean.filter((g) => g !== to), to];
  views.arm.setFrame({ sequence, reached: sequence.length, from: shown.arm, to, t: 1, kind: 'inspect', label: title, playing: false });
  $('anim-caption').textContent = title;
  const max = scaleOf(shown.values);
  $('q-legend').hidden = !showQ;
  $('q-legend-small').hidden = views.table.canvas.dataset.qDigits !== '2';
  $('q-legend-low').textContent = q3(-max);
  $('q-legend-high').textContent = q3(max);
  $('q-bar').style.backgroundImage = LEGEND_GRADIENT;
  const ties = greedyCells(shown.values).length;
  $('q-bar').title = ties > 1 ? `${ties} cells tie at the highest value` : '';
  fillTable(shown, cols, `${title}. Q-values per cell, G1 first, row by row`);
}

/** The update panel for an answer (hidden before the first move); `rule`: the rule's words (the core's). */
export function writeUpdate(answer, config, rule) {
  const r = answer.record;
  $('update-panel').hidden = !r;
  if (!r) return;
  const t = updateText(r, config, rule);
  $('u-move').textContent = t.move;
  $('u-choice').textContent = `How a was chosen: ${t.choice}.`;
  $('u-equation').textContent = t.equation;
  $('u-learning').textContent = t.learning;
  $('u-penalty').textContent = t.penalty;
  $('u-bootstrap').textContent = t.bootstrap;
  $('u-outcome').textContent = t.outcome;
  $('u-outcome').hidden = !t.outcome;
}

/** The caption over the picture for an answer of run `run` (0-based). */
export function titleOf(answer, run) {
  const shown = shownState(answer);
  const p = answer.position;
  const where = answer.record
    ? `run ${run + 1}, episode ${answer.record.episode}, move ${answer.record.step}: state S with ${stateWords(shown.state, shown.arm)}; chose ${cellName(shown.chosen)}`
    : `run ${run + 1}, ${p.finished ? 'trained to the end' : `before episode ${p.episode}`}: state with ${stateWords(shown.state, shown.arm)}`;
  return `Inspector, ${where}`;
}

/** Steps in words, runs as ranges: [1, 2, 3, 6, 8, 9] is "1–3, 6, 8 and 9". */
export function listed(xs) {
  const parts = [];
  for (let i = 0; i < xs.length;) {
    let j = i;
    while (j + 1 < xs.length && xs[j + 1] === xs[j] + 1) j++;
    if (j - i >= 2) parts.push(`${xs[i]}–${xs[j]}`);
    else parts.push(...xs.slice(i, j + 1).map(String));
    i = j + 1;
  }
  return parts.length < 2 ? parts.join('') : `${parts.slice(0, -1).join(', ')} and ${parts[parts.length - 1]}`;
}

/**
 * The greedy tour in words, the sentence beside its numbered path: its cells in order, its
 * length, whether it cleans the table, where ties were broken and which steps chose objects.
 * @param {{sequence: number[], ties: number[], distance: number, steps: number, terminated: boolean}} tour
 * @param {{ whose: string, start: number|null, objects: Set<number> }} o
 */
export function tourText(tour, { whose, start, objects }) {
  const cells = tour.sequence.map(cellName).join(' → ');
  const from = start === null ? '' : ` from the arm's start over ${cellName(start)} (badge 0)`;
  const n = tour.sequence.length;
  const end = tour.terminated ? 'it cleans the table' : 'it does not clean the table before the step limit';
  let text = `Greedy tour of ${whose}${from}: ${cells || 'no move'}; ${n} move${n === 1 ? '' : 's'}, distance ${tour.distance.toFixed(2)}; ${end}.`;
  const tied = tour.ties.flatMap((t, i) => (t > 1 ? [i + 1] : []));
  if (tied.length) text += ` Tied highest values at step${tied.length > 1 ? 's' : ''} ${listed(tied)} were broken at random (another draw could give another tour).`;
  const onObjects = tour.sequence.flatMap((g, i) => (objects.has(g) ? [i + 1] : []));
  if (onObjects.length) text += ` Step${onObjects.length > 1 ? 's' : ''} ${listed(onObjects)} choose${onObjects.length > 1 ? '' : 's'} an object cell (red badge): refused, reward −1.`;
  return text;
}
