// The URL-hash state on its own (no browser): parsing, warnings, round trips.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { applyPreset, defaultsFor, parseHash, serialiseHash, toConfig } from '../../web/js/state.js';

test('the documented example link parses to its values', () => {
  const { state, warnings } = parseHash('#grid=3x3&alpha=0.3&gamma=0.9&epsilon=0.1&max-steps=10&episodes=100&runs=1000&scale=0.1&seed=1');
  assert.deepEqual(warnings, []);
  assert.equal(state.preset, 'paper-3x3');
  assert.equal(state.scale, 0.1);
  assert.equal(state.max_steps, 10);
});

test('serialise → parse is the identity, and the core settings are always written', () => {
  const state = defaultsFor('paper-4x4');
  Object.assign(state, { alpha: 0.25, scale: 0.06, seed: 2 ** 53 - 1, scales: [0, 0.5], classroom: true, start: 3, algorithm: 'q' });
  const hash = serialiseHash(state);
  for (const key of ['preset=paper-4x4', 'grid=4x4', 'alpha=0.25', 'gamma=', 'epsilon=', 'max-steps=', 'episodes=', 'runs=', 'scale=0.06', 'seed=9007199254740991', 'scales=0,0.5', 'classroom=1', 'start=3', 'algorithm=q']) {
    assert.ok(hash.includes(key), `${key} in ${hash}`);
  }
  const { state: back, warnings } = parseHash(hash);
  assert.deepEqual(warnings, []);
  assert.deepEqual(back, state);
});

test('bad values fall back to their defaults with a warning naming them', () => {
  const { state, warnings } = parseHash('alpha=abc&gamma=2&runs=1.5&seed=-1&grid=7x7&bogus=1&scale=-0.1&max-steps=');
  assert.ok(warnings.includes('URL value alpha=abc is not a number; using 0.3'), warnings.join('\n'));
  assert.ok(warnings.some((w) => w.startsWith('URL value gamma=2 is out of range')));
  assert.ok(warnings.some((w) => w.startsWith('URL value runs=1.5 is not a whole number')));
  assert.ok(warnings.some((w) => w.startsWith('URL value seed=-1 is out of range')));
  assert.ok(warnings.some((w) => w.startsWith('URL value grid=7x7')));
  assert.ok(warnings.some((w) => w.startsWith('URL value scale=-0.1 is out of range')));
  assert.ok(warnings.some((w) => w.startsWith('URL value max-steps= is not a number')));
  assert.ok(warnings.includes('URL key bogus is not recognised; ignored'));
  assert.equal(state.alpha, 0.3);
  assert.equal(state.gamma, 0.9);
  assert.equal(state.runs, 1000);
  assert.equal(state.seed, 1);
  assert.equal(state.scale, 0);
});

test('alpha excludes 0; gamma and epsilon include both ends', () => {
  assert.equal(parseHash('alpha=0').warnings.length, 1);
  assert.deepEqual(parseHash('alpha=1&gamma=0&epsilon=1').warnings, []);
});

test('the config has the core’s snake_case keys, and a preset keeps s and the seed', () => {
  const state = parseHash('scale=0.12&seed=7&alpha=0.5').state;
  applyPreset(state, 'paper-4x4');
  const config = toConfig(state);
  assert.deepEqual(Object.keys(config).sort(), ['algorithm', 'alpha', 'distance', 'episodes', 'epsilon', 'epsilon_decay', 'epsilon_min', 'gamma', 'grid', 'max_steps', 'objects', 'preset', 'reward_clean', 'reward_object', 'reward_repeat', 'runs', 'scale', 'seed', 'start'].sort());
  assert.equal(config.grid, '4x4');
  assert.deepEqual(config.objects, [5, 6, 9, 10]);
  assert.equal(config.scale, 0.12);
  assert.equal(config.seed, 7);
  assert.equal(config.alpha, 0.3, 'the preset’s α');
});

test('the page’s fallback defaults equal the core’s default_config and paper_scales', async () => {
  // The page uses these before the worker has loaded the wasm; they must not drift.
  const { readFile } = await import('node:fs/promises');
  const qsd = await import('../../web/pkg/qsd.js');
  qsd.initSync({ module: await readFile(new URL('../../web/pkg/qsd_bg.wasm', import.meta.url)) });
  for (const preset of qsd.presets()) {
    const fallback = toConfig(defaultsFor(preset));
    assert.deepEqual(fallback, qsd.default_config(preset), preset);
    assert.deepEqual(defaultsFor(preset).scales, Array.from(qsd.paper_scales(preset)), `${preset} scales`);
  }
});
