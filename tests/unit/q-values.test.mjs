// The Q-values' scale and greedy marks, and the greedy summary's sentence (pure parts of
// q-values.js and greedy-summary.js).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { divergingRgb, greedyCells, scaleOf } from '../../web/js/views/q-values.js';
import { summaryText } from '../../web/js/panels/greedy-summary.js';

test('the scale is symmetric round 0: white at 0, blue below, orange above', () => {
  assert.equal(scaleOf([0, -0.5, 0.25]), 0.5);
  assert.equal(scaleOf([0, 0]), 1, 'an all-zero row still has a scale');
  assert.deepEqual(divergingRgb(0, 1), [247, 247, 247]);
  assert.deepEqual(divergingRgb(-1, 1), [33, 102, 172]);
  assert.deepEqual(divergingRgb(1, 1), [230, 97, 1]);
  assert.deepEqual(divergingRgb(5, 1), [230, 97, 1], 'clamped');
});

test('every cell at the maximum is a greedy cell (ties all marked)', () => {
  assert.deepEqual(greedyCells([0.1, 0.3, 0.3, -1]), [1, 2]);
  assert.deepEqual(greedyCells([0, 0, 0]), [0, 1, 2]);
});

test('the greedy summary says the share of runs, the mean tour and the inspected run', () => {
  const greedy = { optimal_tour_length: 7, tours: { runs: 161, mean_length: 12.064, gap_bin_width: 0.1, gap_histogram: [] } };
  assert.equal(summaryText(greedy, 200, { run: 0, tour: { terminated: true, distance: 10.24 } }),
    'Greedy: 80.5% of 200 runs clean the table, mean tour 12.06 (shortest tour 7.00); run 1: 10.24.');
  assert.match(summaryText(greedy, 200, null), /Finish this run/);
  assert.match(summaryText(greedy, 200, { run: 2, tour: { terminated: false, distance: 30 } }), /run 3 does not clean the table/);
});
