// The custom-table part of the URL state (no browser): grid=RxC and objects=,
// read through the core's resolution rule (its wasm under Node).

import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { parseHash, serialiseHash, toConfig } from '../../web/js/app/state.js';
import { loadCore } from './core-node.mjs';

let qsd;
let resolve;
before(async () => {
  ({ qsd, resolve } = await loadCore());
});

test('grid=RxC&objects=… round-trips and reaches the config', async () => {
  const { state, warnings } = await parseHash('preset=paper-3x3&grid=2x5&objects=3,1', resolve);
  assert.deepEqual(warnings, []);
  assert.equal(state.preset, 'paper-3x3');
  assert.equal(state.grid, '2x5');
  const hash = serialiseHash(state);
  assert.ok(hash.includes('grid=2x5') && hash.includes('objects=3,1'), hash);
  assert.deepEqual((await parseHash(hash, resolve)).state, state);
  const config = toConfig(state);
  assert.equal(config.grid, '2x5');
  assert.equal(qsd.validate_config(config), null);
});

test('a custom grid without objects is empty, names no preset and says objects=none; a paper grid names its preset', async () => {
  const { state } = await parseHash('grid=5x5', resolve);
  assert.deepEqual(state.objects, []);
  assert.equal(state.preset, null, 'the core’s rule 1: no preset named, no paper grid');
  assert.ok(serialiseHash(state).includes('objects=none'));
  assert.ok(!serialiseHash(state).includes('preset='));
  const four = (await parseHash('grid=4x4', resolve)).state;
  assert.equal(four.preset, 'paper-4x4');
  assert.deepEqual(four.objects, [5, 6, 9, 10]);
  assert.ok(!serialiseHash(four).includes('objects='), 'the paper layout needs no objects key');
});

test('bad layouts fall back with a warning, off-grid objects are the core’s to refuse, the preset restores the paper layout', async () => {
  const { state, warnings } = await parseHash('grid=1x9&objects=a', resolve);
  assert.equal(state.grid, '3x3');
  assert.ok(warnings.some((w) => w.startsWith('URL value grid=1x9')), warnings.join('\n'));
  assert.ok(warnings.some((w) => w.startsWith('URL value objects=a')), warnings.join('\n'));
  const off = await parseHash('grid=2x2&objects=1,7', resolve);
  assert.equal(qsd.validate_config(toConfig(off.state)).field, 'objects');
  const custom = (await parseHash('grid=6x2&objects=0', resolve)).state;
  const restored = qsd.switch_preset(toConfig(custom), 'paper-3x3');
  assert.equal(restored.grid, '3x3');
  assert.deepEqual(restored.objects, [4]);
});

test('the distance models and algorithms of the core are accepted in the link', async () => {
  for (const d of ['euclidean', 'paper-literal', 'metres', 'joint', 'time']) {
    const { state, warnings } = await parseHash(`distance=${d}&algorithm=q`, resolve);
    assert.deepEqual(warnings, []);
    assert.equal(state.distance, d);
    assert.equal(state.algorithm, 'q');
  }
  assert.equal((await parseHash('distance=manhattan', resolve)).warnings.length, 1);
});
