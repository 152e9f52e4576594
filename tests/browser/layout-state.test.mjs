// The custom-table part of the URL state (no browser): grid=RxC and objects=.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { applyPreset, parseHash, serialiseHash, toConfig } from '../../web/js/state.js';

test('grid=RxC&objects=… round-trips and reaches the config', () => {
  const { state, warnings } = parseHash('grid=2x5&objects=3,1');
  assert.deepEqual(warnings, []);
  assert.equal(state.preset, 'paper-3x3');
  assert.equal(state.grid, '2x5');
  assert.deepEqual(state.objects, [1, 3]);
  const hash = serialiseHash(state);
  assert.ok(hash.includes('grid=2x5') && hash.includes('objects=1,3'), hash);
  assert.deepEqual(parseHash(hash).state, state);
  const config = toConfig(state);
  assert.equal(config.grid, '2x5');
  assert.deepEqual(config.objects, [1, 3]);
});

test('a custom grid without objects is empty and says objects=none; a paper grid names its preset', () => {
  const { state } = parseHash('grid=5x5');
  assert.deepEqual(state.objects, []);
  assert.ok(serialiseHash(state).includes('objects=none'));
  const four = parseHash('grid=4x4').state;
  assert.equal(four.preset, 'paper-4x4');
  assert.deepEqual(four.objects, [5, 6, 9, 10]);
  assert.ok(!serialiseHash(four).includes('objects='), 'the paper layout needs no objects key');
});

test('bad layouts fall back with a warning; the preset restores the paper layout', () => {
  const { state, warnings } = parseHash('grid=1x9&objects=a');
  assert.equal(state.grid, '3x3');
  assert.ok(warnings.some((w) => w.startsWith('URL value grid=1x9')), warnings.join('\n'));
  assert.ok(warnings.some((w) => w.startsWith('URL value objects=a')), warnings.join('\n'));
  const off = parseHash('grid=2x2&objects=1,7');
  assert.deepEqual(off.state.objects, [1]);
  assert.ok(off.warnings.some((w) => w.includes('outside the 2x2 grid')));
  const custom = parseHash('grid=6x2&objects=0').state;
  applyPreset(custom, 'paper-3x3');
  assert.equal(custom.grid, '3x3');
  assert.deepEqual(custom.objects, [4]);
});

test('the distance models and algorithms of the core are accepted in the link', () => {
  for (const d of ['euclidean', 'paper-literal', 'metres', 'joint', 'time']) {
    const { state, warnings } = parseHash(`distance=${d}&algorithm=q`);
    assert.deepEqual(warnings, []);
    assert.equal(state.distance, d);
    assert.equal(state.algorithm, 'q');
  }
  assert.equal(parseHash('distance=manhattan').warnings.length, 1);
});
