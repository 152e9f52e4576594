// The sentences that say what a finished result's greedy policies do (web/js/app/labels.js): run 1's
// tour against the shortest, named as run 1's, and the share of all runs whose greedy policy
// cleans the table, so a reader never takes one run's figure for the average.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { allRunsText, gapText } from '../../web/js/app/labels.js';

const greedy = (over) => ({
  sequence: [0, 1, 2, 5, 8, 7, 6, 3],
  sequence_distance: 10.24,
  terminated: true,
  optimal_tour_length: 7,
  gap: 0.4628,
  success_rate: 0.805,
  ...over,
});

test('run 1’s tour is named as run 1’s, with its gap to the shortest tour', () => {
  assert.equal(gapText(greedy()), 'Run\u00a01’s greedy policy moves 46% further than the shortest tour (7.00).');
  assert.equal(
    gapText(greedy(), { moves: true }),
    'Run\u00a01’s greedy policy cleans the table in 8 moves (distance 10.24) and moves 46% further than the shortest tour (7.00).',
  );
  assert.equal(gapText(greedy({ gap: 0, sequence_distance: 7 })), 'Run\u00a01’s greedy policy moves as little as the shortest tour (7.00).');
});

test('a greedy policy that does not clean the table is not compared', () => {
  const g = greedy({ terminated: false, gap: null });
  assert.equal(gapText(g), 'Run\u00a01’s greedy policy does not clean the table, so it cannot be compared with the shortest tour (7.00).');
  assert.match(gapText(g, { moves: true }), /^Run\u00a01’s greedy policy does not clean the table in 8 moves \(distance 10\.24\), so/);
});

test('without a shortest tour, only the status says what the tour does', () => {
  const g = greedy({ optimal_tour_length: null, gap: null });
  assert.equal(gapText(g), '');
  assert.equal(gapText(g, { moves: true }), 'Run\u00a01’s greedy policy cleans the table in 8 moves (distance 10.24).');
  assert.equal(gapText(undefined), '');
});

test('the share over all runs', () => {
  assert.equal(allRunsText(greedy(), 1000), 'Over all 1000 runs, 80.5% of greedy policies clean the table.');
  assert.equal(allRunsText(undefined, 1000), '');
});
