// Learning spreads: a scrubber over the episodes of the inspected run (the run picked in
// Inside the learner). Each position asks the core (worker `spread`, crate/src/inspect/
// spread.rs) for the run trained again from its start to the end of episode k: Q(start
// state, ·), the greedy tour, and how often each state was visited. The answer lives in
// `session.spread`; `render` draws it (a view of the store, derived-views.js). While the
// slider is dragged only the latest position is asked for once the answer before it is in.

import { toConfig } from '../app/state.js';
import { fillStartRow, paintVisits } from '../views/spread-view.js';
import { tourText } from '../views/inspector-view.js';
import { cellName } from '../views/update-text.js';
import { gridSize } from '../views/layout.js';
import { pickedRun } from './inspector.js';

const $ = (id) => document.getElementById(id);

/** `n thing` or `n things`. */
const count = (n, thing) => `${n} ${thing}${n === 1 ? '' : 's'}`;

/**
 * The sentence above the pictures: where the run is and how much of the table it has seen.
 * @param {object} s the core's spread answer
 */
export function summaryText(s) {
  const run = `Run ${s.run + 1}`;
  if (s.episode === 0) return `${run} before its first episode: every Q-value is still 0 and no state has been visited (${s.states} states in all).`;
  return `${run} after episode ${s.episode} of ${s.episodes}: ${count(s.moves, 'move')} so far; seen ${s.seen} of ${s.states} states.`;
}

/**
 * What the heat map shows, in numbers: per number of clean cells, how many states were seen.
 * @param {object} s the core's spread answer
 */
export function levelsText(s) {
  const free = s.levels.length - 1;
  const what = `A state says which of the ${free} free cells are clean, so there are 2^${free} = ${s.states}.`;
  const parts = s.levels.map((l) => `${l.clean} clean: ${l.seen} of ${count(l.states, 'state')} (${count(l.moves, 'visit')})`);
  const most = Math.max(0, ...s.levels.map((l) => l.visits[0] ?? 0));
  return `${what} By number of clean cells: ${parts.join('; ')}. The darkest stripe is the most visited state, ${count(most, 'visit')} (the shades follow the logarithm of the visits, so a state visited once still shows).`;
}

/**
 * Why rows are still 0, from the numbers: the unseen states, the all-clean state.
 * @param {object} s the core's spread answer
 */
export function whyText(s) {
  const unseen = s.states - s.seen;
  const last = s.levels.at(-1);
  const never = `${unseen} state${unseen === 1 ? ' has' : 's have'} never been visited, so ${unseen === 1 ? 'its' : 'their'} Q-values are all still 0: a value changes only when the arm is in that state and makes a move (Eq. 3 updates Q(S,a) of the state S it left).`;
  const end = last.states === 1 ? ` The all-clean state (${last.clean} clean) ends the episode, so it is never left and its row stays 0 by design.` : '';
  const flow = ' How reward flows back: cleaning a cell pays +1 at once, and each update adds γ × the best value of the state it leads to, so what the states near the all-clean end have learned reaches the start state one move back per update; the states visited most (dark) learn first.';
  return s.episode === 0 ? '' : `${never}${end}${flow}`;
}

/** @param {object} app the page (main.js) */
export function createSpread(app) {
  const { session } = app;
  const sp = session.spread;

  /** The config and run the scrubber is about now (the settings', the inspector's picked run). */
  function subject() {
    const config = toConfig(session.state);
    return { config, run: pickedRun(session), key: `${JSON.stringify(config)}#${pickedRun(session)}` };
  }

  /**
   * Show episode `k`: it is the scrubber's position at once (a drag's thumb is never pulled
   * back), and the answer follows; while one is asked for, only the latest position is next.
   */
  function to(k) {
    sp.episode = k;
    sp.want = k;
    if (!app.validation.canStart()) return Promise.resolve();
    sp.pending ??= (async () => {
      try {
        while (sp.want !== null) {
          const episode = sp.want;
          sp.want = null;
          const { config, run, key } = subject();
          const answer = await app.engine.request({ type: 'spread', config, run, episode });
          if (answer.error) {
            sp.error = answer.error.message;
          } else {
            Object.assign(sp, { key, config, error: null, answer: answer.spread });
          }
          app.store.changed();
        }
      } catch (e) {
        // The engine restarted under the request: said, never thrown.
        sp.error = `Learning spreads: ${e.message}`;
      } finally {
        sp.pending = null;
      }
    })();
    return sp.pending;
  }

  /** The settings or the picked run changed: a scrubber already shown follows them. */
  function follow() {
    if (!sp.answer && !sp.error) return Promise.resolve();
    if (sp.key === subject().key) return Promise.resolve();
    const episodes = Number(toConfig(session.state).episodes) || 0;
    return to(Math.min(sp.episode, episodes));
  }

  /** The episode typed or dragged to: a whole number 0 to Episodes, else a visible error. */
  function read(input) {
    const episodes = Number(toConfig(session.state).episodes) || 0;
    const text = input.value.trim();
    const k = Number(text);
    if (text === '' || !Number.isInteger(k) || k < 0 || k > episodes) {
      sp.error = `After episode: must be a whole number 0 to ${episodes} (the settings’ Episodes), got ${text === '' ? 'nothing' : JSON.stringify(text)}.`;
      app.store.changed();
      return null;
    }
    return k;
  }

  /** A view of the store: the controls (written only when the model changed), the pictures. */
  const drawn = { max: null, episode: null, answer: null, error: undefined };
  function render() {
    const episodes = Number(toConfig(session.state).episodes) || 0;
    if (drawn.max !== episodes) {
      drawn.max = episodes;
      for (const id of ['spread-range', 'spread-episode']) $(id).max = String(episodes);
    }
    if (drawn.episode !== sp.episode) {
      drawn.episode = sp.episode;
      $('spread-range').value = String(sp.episode);
      $('spread-episode').value = String(sp.episode);
    }
    if (drawn.error !== sp.error) {
      drawn.error = sp.error;
      $('e-spread').textContent = sp.error ?? '';
      $('e-spread').hidden = !sp.error;
    }
    // An answer about other settings (they changed and could not be asked about) is not shown.
    const stale = Boolean(sp.answer) && !sp.pending && sp.key !== subject().key;
    $('spread-view').hidden = !sp.answer || stale;
    const s = sp.answer;
    if (drawn.answer === s) return;
    drawn.answer = s;
    if (!s) return;
    const { cols } = gridSize(sp.config.grid);
    $('spread-summary').textContent = summaryText(s);
    $('spread-q-caption').textContent = `Q(start state, ·) of run ${s.run + 1} after episode ${s.episode}: the value of cleaning each cell first, from the start (every cell not clean${s.arm === null || s.arm === undefined ? '' : `, the arm over ${cellName(s.arm)}`}). ★: the highest, the greedy first choice.`;
    fillStartRow($('spread-q-body'), s, cols);
    const objects = new Set([...s.start].flatMap((c, g) => (c === '-' ? [g] : [])));
    const start = Number.isInteger(sp.config.start) ? sp.config.start : null;
    $('spread-tour').textContent = tourText(s.greedy, { whose: `run ${s.run + 1} after episode ${s.episode}`, start, objects });
    paintVisits($('spread-heat'), s.levels);
    $('spread-levels').textContent = levelsText(s);
    $('spread-why').textContent = whyText(s);
  }

  const { actions } = app;
  $('spread-range').addEventListener('input', () => {
    const k = read($('spread-range'));
    if (k !== null) actions.spreadTo(k);
  });
  $('spread-episode').addEventListener('change', () => {
    const k = read($('spread-episode'));
    if (k !== null) actions.spreadTo(k);
  });
  $('f-inspect-run').addEventListener('change', () => actions.spreadFollow());

  return { to, follow, render };
}
