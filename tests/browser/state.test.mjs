// The URL-hash state on its own (no browser): the core's wasm under Node
// hands over its schema and resolves the link's config keys, as the page's
// worker does.

import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { FIELDS, PRESETS, defaultsFor, parseHash, presetScales, serialiseHash, toConfig } from '../../web/js/app/state.js';
import { loadCore } from './core-node.mjs';

let qsd;
let resolve;
before(async () => {
  ({ qsd, resolve } = await loadCore());
});

test('the page’s fields, presets and option lists are the core’s', () => {
  const schema = qsd.schema();
  for (const f of schema.fields) {
    assert.equal(FIELDS[f.key].url, f.flag);
    assert.equal(FIELDS[f.key].allowed, f.allowed);
  }
  assert.deepEqual(Object.keys(PRESETS), schema.presets.map((p) => p.name));
  assert.deepEqual(FIELDS.algorithm.values, ['q', 'qsd', 'sarsa', 'expected-sarsa', 'shaped', 'aware']);
  assert.equal(defaultsFor('paper-4x4').scales, '0,0.04,0.06,0.08,0.1,0.12');
});

test('the documented example link parses to its values', async () => {
  const { state, warnings } = await parseHash('#grid=3x3&alpha=0.3&gamma=0.9&epsilon=0.1&max-steps=10&episodes=100&runs=1000&scale=0.1&seed=1', resolve);
  assert.deepEqual(warnings, []);
  assert.equal(state.preset, 'paper-3x3');
  assert.equal(state.scale, 0.1);
  assert.equal(state.max_steps, 10);
});

test('serialise → parse is the identity, and the core settings are always written', async () => {
  const state = defaultsFor('paper-4x4');
  Object.assign(state, { alpha: 0.25, scale: 0.06, seed: 2 ** 53 - 1, scales: '0,0.5', classroom: true, start: 3, algorithm: 'q' });
  const hash = serialiseHash(state);
  for (const key of ['preset=paper-4x4', 'grid=4x4', 'alpha=0.25', 'gamma=', 'epsilon=', 'max-steps=', 'episodes=', 'runs=', 'scale=0.06', 'seed=9007199254740991', 'scales=0,0.5', 'classroom=1', 'start=3', 'algorithm=q']) {
    assert.ok(hash.includes(key), `${key} in ${hash}`);
  }
  const { state: back, warnings } = await parseHash(hash, resolve);
  assert.deepEqual(warnings, []);
  assert.deepEqual(back, state);
});

test('bad values fall back to their defaults with the core’s reason', async () => {
  const { state, warnings } = await parseHash('alpha=abc&gamma=2&runs=1.5&seed=-1&grid=7x7x&bogus=1&scale=-0.1&max-steps=&alpha=0x1', resolve);
  const has = (prefix) => assert.ok(warnings.some((w) => w.startsWith(prefix)), `${prefix} in\n${warnings.join('\n')}`);
  has('URL value alpha=0x1: must be in (0, 1]');
  has('URL key alpha is given more than once');
  has('URL value gamma=2: must be in [0, 1]');
  has('URL value runs=1.5');
  has('URL value seed=-1');
  has('URL value grid=7x7x');
  has('URL value scale=-0.1');
  has('URL value max-steps=');
  assert.ok(warnings.includes('URL key bogus is not recognised; ignored'));
  assert.deepEqual([state.alpha, state.gamma, state.runs, state.seed, state.scale], [0.3, 0.9, 1000, 1, 0]);
});

test('a key named like an Object.prototype member is just unknown', async () => {
  for (const key of ['toString', 'constructor', '__proto__', 'hasOwnProperty', 'valueOf']) {
    const { state, warnings } = await parseHash(`alpha=0.5&${key}=1`, resolve);
    assert.deepEqual(warnings, [`URL key ${key} is not recognised; ignored`]);
    assert.equal(state.alpha, 0.5);
  }
});

test('the page’s own limits are tighter than the core’s, and say both', async () => {
  const { state, warnings } = await parseHash('runs=200000&episodes=20000', resolve);
  assert.equal(state.runs, 1000);
  assert.equal(state.episodes, 100);
  assert.ok(warnings.some((w) => w.includes('at most 100000') && w.includes('[1, 1000000]')), warnings.join('\n'));
});

test('hexadecimal and infinities are refused as on the command line', async () => {
  for (const link of ['alpha=0x1', 'runs=0x10', 'alpha=Infinity', 'scale=1e400']) {
    const { warnings } = await parseHash(link, resolve);
    assert.equal(warnings.length, 1, `${link}: ${warnings}`);
  }
});

test('the config has the core’s snake_case keys, and a preset keeps s and the seed', async () => {
  const { state } = await parseHash('scale=0.12&seed=7&alpha=0.5', resolve);
  // The page's Preset menu asks the core (worker 'switch-preset'): the preset's values, s and the seed kept.
  const config = qsd.switch_preset(toConfig(state), 'paper-4x4');
  assert.deepEqual(Object.keys(config).sort(), Object.keys(PRESETS['paper-4x4'].config).sort());
  assert.equal(config.grid, '4x4');
  assert.deepEqual(config.objects, [5, 6, 9, 10]);
  assert.equal(config.scale, 0.12);
  assert.equal(config.seed, 7);
  assert.equal(config.alpha, 0.3, 'the preset’s α');
  assert.equal(presetScales('paper-4x4'), '0,0.04,0.06,0.08,0.1,0.12', 'and the paper’s scales for its sweep');
  assert.throws(() => qsd.switch_preset(toConfig(state), 'paper-5x5'), (e) => e.kind === 'unknown-name' && e.field === 'preset');
});
