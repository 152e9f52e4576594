// The sentences beside Learning spreads (web/js/panels/spread.js): every number of the core's
// answer said in plain words, the singular where a count is 1, the all-clean state's zero row
// explained, and nothing to explain before the first episode.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { levelsText, summaryText, whyText } from '../../web/js/panels/spread.js';

/** A 2-free-cell answer (4 states): 0 clean seen 3 times, 1 clean one of two seen, S_T never left. */
const answer = (over) => ({
  run: 2,
  episode: 3,
  episodes: 10,
  moves: 6,
  states: 4,
  seen: 2,
  levels: [
    { clean: 0, states: 1, seen: 1, moves: 3, visits: [3] },
    { clean: 1, states: 2, seen: 1, moves: 3, visits: [3, 0] },
    { clean: 2, states: 1, seen: 0, moves: 0, visits: [0] },
  ],
  ...over,
});

test('the summary says where the run is and how many states it has seen', () => {
  assert.equal(
    summaryText(answer()),
    'Run 3 after episode 3 of 10: 6 moves so far; seen 2 of 4 states.',
  );
  assert.match(summaryText(answer({ episode: 0, moves: 0, seen: 0 })), /^Run 3 before its first episode: every Q-value is still 0/);
});

test('the levels are counted in words, with the most visited state', () => {
  assert.equal(
    levelsText(answer()),
    'A state says which of the 2 free cells are clean, so there are 2^2 = 4. By number of clean cells: 0 clean: 1 of 1 state (3 visits); 1 clean: 1 of 2 states (3 visits); 2 clean: 0 of 1 state (0 visits). The darkest stripe is the most visited state, 3 visits (the shades follow the logarithm of the visits, so a state visited once still shows).',
  );
});

test('why rows are 0: the unseen states counted, the all-clean state never left', () => {
  const why = whyText(answer());
  assert.match(why, /^2 states have never been visited, so their Q-values are all still 0/);
  assert.match(why, /The all-clean state \(2 clean\) ends the episode, so it is never left/);
  assert.match(whyText(answer({ seen: 3 })), /^1 state has never been visited, so its Q-values/);
  assert.equal(whyText(answer({ episode: 0 })), '');
});
