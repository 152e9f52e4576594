// The inspector's update text: the numbers of a record written into its rule's equation, the
// learning step and the distance penalty apart, and how the cell was chosen. The records are
// the core's first moves of paper-3x3, s = 0.1, seed 7, run 0 (checked by hand below).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { q3, short, updateText, choiceText } from '../../web/js/views/update-text.js';

const config = { algorithm: 'qsd', alpha: 0.3, gamma: 0.9, scale: 0.1, epsilon: 0.14 };
// The rules' words as the core's schema gives them (crate/src/learn/rules/: Rule::BOOTSTRAP_WORDS, PENALTY_PLACE).
const QSD = { bootstrap: 'max Q(S′,·)', penalty: 'outside' };
const Q = { short: 'Q-learning', bootstrap: 'max Q(S′,·)', penalty: 'none' };
const SHAPED = { bootstrap: 'max Q(S′,·)', penalty: 'inside' };
// Move 2: from G5 to G7, 1.414 cells, reward 1, Q(S,a) 0 → 0.3 × 1 − 0.1 × 1.414 = 0.159.
const move2 = {
  episode: 1, step: 2, state: '0000-0000', arm: 4, action: 6, explored: false, ties: 8, reward: 1,
  distance: 1.4142135381698608, scaled_distance: 0.1414213627576828, penalty: 0.1414213627576828,
  q_before: 0, bootstrap: 0, target: 1, learning_step: 0.30000001192092896, q_after: 0.15857864916324615,
  next_state: '0000-0100', terminated: false, truncated: false,
};

test('numbers: three decimals with a true minus, parameters as written', () => {
  assert.equal(q3(-0.30000001192092896), '−0.300');
  assert.equal(q3(-0.0000001), '0.000');
  assert.equal(short(0.3), '0.3');
  assert.equal(short(-0.01), '−0.01');
});

test('Eq. 3 is written with the record’s numbers, the penalty outside the bracket', () => {
  const t = updateText(move2, config, QSD);
  assert.equal(t.equation, 'Q(S,a) ← 0.000 + 0.3 × [1 + 0.9 × 0.000 − 0.000] − 0.1 × 1.414 = 0.159');
  assert.equal(t.learning, 'learning step α × [target − Q(S,a)] = 0.3 × [1.000 − 0.000] = 0.300');
  assert.equal(t.penalty, 'distance penalty s × d = 0.1 × 1.414 = 0.141');
  assert.equal(t.choice, 'greedy (8 tied, one picked at random)');
  assert.equal(t.move, 'Episode 1, move 2: from G5 to G7, d = 1.414, reward r = 1');
  // By hand: the parts add up to the new value.
  assert.ok(Math.abs(0 + 0.3 - 0.1414 - 0.15857864916324615) < 1e-3);
});

test('Eq. 1 has no penalty; shaped puts it inside the target', () => {
  assert.doesNotMatch(updateText(move2, { ...config, algorithm: 'q' }, Q).equation, /0\.1 × 1\.414/);
  assert.equal(updateText(move2, { ...config, algorithm: 'q' }, Q).penalty, 'distance penalty: none (Q-learning ignores s)');
  assert.equal(updateText(move2, { ...config, algorithm: 'shaped' }, SHAPED).equation,
    'Q(S,a) ← 0.000 + 0.3 × [1 − 0.1 × 1.414 + 0.9 × 0.000 − 0.000] = 0.159');
});

test('the first move starts from nowhere; an explored move says ε; the end says why', () => {
  const first = { ...move2, step: 1, arm: null, explored: true, ties: 9, terminated: true };
  const t = updateText(first, config, QSD);
  assert.match(t.move, /from the start \(not moved yet\)/);
  assert.equal(t.choice, 'random move (ε)');
  assert.match(t.bootstrap, /S_T/);
  assert.match(t.equation, /0\.9 × 0 −/);
  assert.equal(t.outcome, 'The table is clean: the episode ends.');
  assert.equal(choiceText({ explored: false, ties: 1 }), 'greedy (the one highest value)');
});
