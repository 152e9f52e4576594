// Be the arm: the student plays one episode on the settings' table, a button
// "Clean G1" … per cell (the keyboard alone will do). The core scores every
// move as the learner's are (inspect/play.rs: Eq. 2's reward, Algorithm 2's
// distance, s × d of Eq. 3, the step limit); the arm moves on the pictures;
// the end sets the student's tour beside the shortest tour and the learned
// greedy policy's, in numbers. The game lives in `session.play`.

import { toConfig } from '../app/state.js';
import { say } from '../app/notices.js';
import { cellName, qn } from '../views/update-text.js';
import { settingsKey } from '../app/derived-views.js';
import { gridSize } from '../views/layout.js';

const $ = (id) => document.getElementById(id);

/** A reward with its sign, a minus as the page prints one (−1.00, +1.00). */
const signed = (x) => (x > 0 ? `+${qn(x, 2)}` : qn(x, 2));

const WHAT = { cleaned: 'cleaned it', object: 'an object: a failed state, nothing cleaned', repeat: 'already clean' };

/**
 * The end of a played episode in words: the student's tour, the shortest, the learner's.
 * @param {object} played the core's `played` answer (terminated or truncated)
 * @param {object|null} learner run 1's greedy tour of a result of the same settings, or null
 */
export function endText(played, learner) {
  const yours = played.distance.toFixed(2);
  const best = played.optimal_tour_length.toFixed(2);
  const steps = played.moves.length;
  const learned = !learner ? 'Train these settings to compare with the learner’s tour.'
    : learner.terminated ? `The learner’s greedy tour (run 1, after training): ${Number(learner.sequence_distance).toFixed(2)} in ${learner.sequence.length} moves.`
      : 'The learner’s greedy tour (run 1, after training) does not clean the table.';
  if (!played.terminated) {
    return `The step limit ended your episode after ${steps} moves, the table not clean: reward ${played.reward.toFixed(2)}, distance ${yours}. The shortest tour that cleans it: ${best}. ${learned}`;
  }
  const verdict = played.shortest ? 'That is the shortest tour there is!' : `The shortest tour is ${best} in ${played.optimal_steps} moves.`;
  return `Table clean: your tour ${yours} in ${steps} moves (reward ${played.reward.toFixed(2)}). ${verdict} ${learned}`;
}

/** @param {object} app the page (main.js) */
export function createBeTheArm(app) {
  const { session, views } = app;

  /** The start cell of a config (null: the first move is free). */
  const startOf = (config) => (Number.isInteger(config.start) ? config.start : null);

  function buttonsFor(config) {
    const { rows, cols } = gridSize(config.grid);
    const objects = new Set(config.objects);
    const buttons = Array.from({ length: rows * cols }, (_, g) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.dataset.cell = String(g);
      b.textContent = `Clean ${cellName(g)}`;
      if (objects.has(g)) {
        b.classList.add('object');
        b.setAttribute('aria-label', `Clean ${cellName(g)} (an object stands there)`);
      }
      b.addEventListener('click', () => app.actions.playMove(g));
      return b;
    });
    $('play-cells').style.gridTemplateColumns = `repeat(${cols}, minmax(4.2rem, 1fr))`;
    $('play-cells').replaceChildren(...buttons);
  }

  /** Start an episode on the settings' table. */
  async function start() {
    await views.controls.settled();
    if (!app.validation.canStart()) return;
    const config = toConfig(session.state);
    session.play = { config, cells: [], played: null };
    buttonsFor(config);
    views.animator.clear();
    $('play-board').hidden = false;
    say(`Be the arm: ${config.grid} table, at most ${config.max_steps} moves. Choose the first cell to clean.`, true);
    $('play-cells').firstChild?.focus();
  }

  /** Ask the core to score `cells`; the answer becomes the game's, or a refusal is said. */
  async function score(cells) {
    const game = session.play;
    const answer = await app.engine.request({ type: 'play', config: game.config, cells });
    if (session.play !== game) return false; // a new game started meanwhile
    if (answer.error) {
      say(`Be the arm: ${answer.error.message}`, true);
      return false;
    }
    game.cells = cells;
    game.played = answer.played;
    return true;
  }

  async function move(g) {
    const game = session.play;
    if (!game) return say('Press Be the arm to start an episode.', true);
    if (game.played && (game.played.terminated || game.played.truncated)) return say('This episode is over: press Be the arm to play again.', true);
    if (!(await score([...game.cells, g]))) return;
    const m = game.played.moves.at(-1);
    views.animator.extend(game.cells, { kind: 'play', label: `Your episode: move ${game.cells.length}` }, startOf(game.config));
    const over = game.played.terminated || game.played.truncated;
    say(`Move ${game.cells.length}: ${cellName(g)}, ${WHAT[m.outcome]}; reward ${signed(m.reward)}, distance ${m.distance.toFixed(2)}.${over ? ' The episode is over: your tour is compared under Be the arm.' : ''}`, true);
  }

  /** The settings changed: a game on another table is over (its board would describe the old one). */
  function settingsChanged() {
    const game = session.play;
    if (!game || JSON.stringify(game.config) === settingsKey(session)) return;
    session.play = null;
    $('play-board').hidden = true;
    say('Settings changed: press Be the arm to play on the table shown now.', true);
  }

  async function undo() {
    const game = session.play;
    if (!game || game.cells.length === 0) return say('No move to take back.', true);
    await score(game.cells.slice(0, -1));
    if (game.cells.length) views.animator.extend(game.cells, { kind: 'play', label: `Your episode: move ${game.cells.length}` }, startOf(game.config));
    else {
      game.played = null;
      views.animator.clear();
    }
  }

  /** A view of the store (derived-views.js): the board, the moves and the end, from `session.play`. */
  let drawn = null;
  function render() {
    const game = session.play;
    $('play-undo').setAttribute('aria-disabled', String(!game?.cells.length));
    if (game === drawn?.game && game?.played === drawn?.played) return;
    drawn = { game, played: game?.played };
    if (!game) return;
    const moves = game.played?.moves ?? [];
    const over = Boolean(game.played && (game.played.terminated || game.played.truncated));
    const last = moves.at(-1);
    const clean = new Set(last ? [...last.state].flatMap((c, g) => (c === '1' ? [g] : [])) : []);
    for (const b of $('play-cells').children) {
      const g = Number(b.dataset.cell);
      b.classList.toggle('clean', clean.has(g));
      b.classList.toggle('arm', last?.cell === g);
      b.setAttribute('aria-disabled', String(over));
      if (!b.classList.contains('object')) b.setAttribute('aria-label', `Clean ${cellName(g)}${clean.has(g) ? ' (clean already)' : ''}`);
    }
    $('play-rows').replaceChildren(...moves.map((m, i) => {
      const tr = document.createElement('tr');
      for (const text of [String(i + 1), cellName(m.cell), WHAT[m.outcome], signed(m.reward), m.distance.toFixed(2), m.scaled_distance.toFixed(3)]) {
        const td = document.createElement('td');
        td.textContent = text;
        tr.append(td);
      }
      return tr;
    }));
    const total = game.played ? `${moves.length} move${moves.length === 1 ? '' : 's'} so far: reward ${game.played.reward.toFixed(2)}, distance ${game.played.distance.toFixed(2)}.` : 'No move yet.';
    $('play-now').textContent = over ? '' : total;
    $('play-result').hidden = !over;
    if (over) {
      const { result } = session;
      const same = result && JSON.stringify(result.config) === JSON.stringify(game.config);
      $('play-result').textContent = endText(game.played, same ? result.parsed.greedy : null);
    }
  }

  $('play-start').addEventListener('click', () => app.actions.playStart());
  $('play-undo').addEventListener('click', () => app.actions.playUndo());

  return { start, move, undo, settingsChanged, render };
}
