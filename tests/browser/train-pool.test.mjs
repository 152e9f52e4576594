// Train split over the pool's workers (web/js/app/train-pool.js): the result JSON is byte for
// byte the CLI's `qsd train --format json` for any number of workers (1, 2, 3, 7), on 3×3 and
// 4×4 and for every rule; a worker killed mid-training (terminated, or a wasm panic) is
// replaced and its block trained again, the result still the same bytes; Pause, Step episode
// and Reset keep working. Every wait is on the page's state, never a fixed time.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { downloaded, launch, openLab } from './harness.mjs';

let env;
before(async () => {
  env = await launch();
  // A sweep's worker count follows the cores (sweep-pool.js): the same on any machine here.
  await env.context.addInitScript(() => Object.defineProperty(Navigator.prototype, 'hardwareConcurrency', { get: () => 2 }));
});
after(async () => { await env?.close(); });

const BASE = { alpha: '0.3', gamma: '0.9', epsilon: '0.1', 'max-steps': '10', seed: '3' };
const CASES = [
  { preset: 'paper-3x3', algorithm: 'q', episodes: '60', runs: '23', scale: '0' },
  { preset: 'paper-3x3', algorithm: 'qsd', episodes: '60', runs: '23', scale: '0.1' },
  { preset: 'paper-4x4', algorithm: 'qsd', 'max-steps': '20', episodes: '40', runs: '11', scale: '0.05' },
  { preset: 'paper-3x3', algorithm: 'sarsa', episodes: '40', runs: '9', scale: '0.1' },
  { preset: 'paper-4x4', algorithm: 'expected-sarsa', 'max-steps': '20', episodes: '30', runs: '8', scale: '0.1' },
  { preset: 'paper-3x3', algorithm: 'shaped', episodes: '40', runs: '10', scale: '0.1' },
  { preset: 'paper-3x3', algorithm: 'aware', episodes: '40', runs: '10', scale: '0.1' },
];

function cli(settings) {
  const bin = process.env.QSD_BIN;
  assert.ok(bin && existsSync(bin), 'QSD_BIN must point at the release qsd binary (e.g. QSD_BIN=target/release/qsd)');
  const args = ['train', ...Object.entries(settings).flatMap(([k, v]) => [`--${k}`, v]), '--format', 'json'];
  return execFileSync(bin, args, { encoding: 'utf8', maxBuffer: 64 << 20 }).replace(/\r?\n$/, '');
}

const hashOf = (settings, workers) => new URLSearchParams({ ...settings, workers: String(workers), auto: '0' }).toString();

/** Read `settings` into the page as a link (read on hashchange) and wait until it has settled. */
async function goToHash(page, settings, workers) {
  await page.evaluate((h) => { location.hash = h; }, hashOf(settings, workers));
  await page.waitForFunction(([s, w]) => {
    const { config, state } = window.qsdLab;
    return config.algorithm === s.algorithm && String(config.runs) === s.runs && String(config.episodes) === s.episodes
      && String(config.scale) === s.scale && String(config.max_steps) === s['max-steps'] && state.workers === w;
  }, [settings, workers]);
  await page.evaluate(() => window.qsdLab.settled());
}

/**
 * Press `button` and wait until the run it starts (a new run id; the same with `sameRun`: a
 * resumed one) has `status`; returns the run.
 */
async function press(page, button, status = 'finished', { sameRun = false } = {}) {
  const before = await page.evaluate(() => window.qsdLab.run.id) - (sameRun ? 1 : 0);
  await page.getByRole('button', { name: button, exact: true }).click();
  await page.waitForFunction(([id, s]) => window.qsdLab.run.id > id && window.qsdLab.run.status === s, [before, status], { timeout: 120_000 });
  return page.evaluate(() => window.qsdLab.run);
}

for (const workers of [1, 2, 3, 7]) {
  test(`Train on ${workers} worker(s) gives the CLI's bytes for every rule, 3×3 and 4×4`, async () => {
    const { page, errors } = await openLab(env, hashOf({ ...BASE, ...CASES[0] }, workers));
    for (const c of CASES) {
      const settings = { ...BASE, ...c };
      const expected = cli(settings);
      await goToHash(page, settings, workers);
      await press(page, 'Train');
      const pool = await page.evaluate(() => window.qsdLab.trainPool);
      assert.equal(pool.size, workers, 'the pool has the workers asked for');
      assert.equal(pool.blocks, Math.min(workers, Number(c.runs)), 'one block per worker');
      const json = await page.evaluate(() => window.qsdLab.lastResultJson);
      assert.equal(json, expected, `${c.preset} ${c.algorithm}: the page's result is the CLI's`);
    }
    // What Export JSON downloads is that result.
    const { text } = await downloaded(page, 'Export JSON');
    assert.equal(text.replace(/\r?\n$/, ''), cli({ ...BASE, ...CASES.at(-1) }));
    assert.deepEqual(errors, []);
    await page.close();
  });
}

// Mid-training for certain, however fast the machine: at 20 episode rounds a second the 300
// episodes take 15 s, and the worker is killed at episode 2; then full speed to the end.
for (const panic of [false, true]) {
  test(`a worker ${panic ? 'that panics' : 'terminated'} mid-training has its block trained again: the same bytes`, async () => {
    const settings = { ...BASE, preset: 'paper-4x4', algorithm: 'qsd', 'max-steps': '30', episodes: '300', runs: '24', scale: '0.05' };
    const expected = cli(settings);
    const { page, errors } = await openLab(env, `${hashOf(settings, 3)}&pace=20`);
    const before = await page.evaluate(() => window.qsdLab.trainPool);
    await page.getByRole('button', { name: 'Train', exact: true }).click();
    await page.waitForFunction(() => window.qsdLab.run.status === 'running' && window.qsdLab.run.progress?.episode >= 2);
    await page.evaluate((p) => window.qsdLab.killTrainWorker(1, p), panic);
    await page.waitForFunction((n) => window.qsdLab.trainPool.retrained > n, before.retrained);
    await page.getByLabel('Training pace').selectOption('max');
    await page.waitForFunction(() => window.qsdLab.run.status === 'finished', null, { timeout: 120_000 });
    const pool = await page.evaluate(() => window.qsdLab.trainPool);
    assert.equal(pool.crashes, before.crashes + 1, 'the worker was replaced once');
    assert.equal(pool.retrained, before.retrained + 1, 'its block was trained again, once');
    assert.equal(pool.size, 3);
    assert.equal(await page.evaluate(() => window.qsdLab.lastResultJson), expected);
    // A panic is reported in the worker's console (console_error_panic_hook); nothing else fails.
    assert.deepEqual(errors.filter((e) => !(panic && /debug_panic|panicked|RuntimeError|unreachable/.test(e))), []);
    await page.close();
  });
}

test('a worker killed while paused trains its block again on Train: the same bytes', async () => {
  const settings = { ...BASE, preset: 'paper-3x3', algorithm: 'qsd', episodes: '80', runs: '40', scale: '0.1' };
  const { page, errors } = await openLab(env, hashOf(settings, 2));
  for (const episode of [1, 2]) {
    await page.getByRole('button', { name: 'Step episode', exact: true }).click();
    await page.waitForFunction((e) => window.qsdLab.run.status === 'paused' && window.qsdLab.run.progress?.episode === e, episode);
  }
  await page.evaluate(() => window.qsdLab.killTrainWorker(0));
  await press(page, 'Train', 'finished', { sameRun: true });
  assert.equal(await page.evaluate(() => window.qsdLab.trainPool.retrained), 1);
  assert.equal(await page.evaluate(() => window.qsdLab.lastResultJson), cli(settings));
  assert.deepEqual(errors, []);
  await page.close();
});

test('Pause, Train (resume), Step episode and Reset on a split Train', async () => {
  const settings = { ...BASE, preset: 'paper-3x3', algorithm: 'qsd', episodes: '400', runs: '200', scale: '0.1', pace: '20' };
  const { page, errors } = await openLab(env, hashOf(settings, 2));
  // Step episode: one episode of every block, then paused.
  await page.getByRole('button', { name: 'Step episode', exact: true }).click();
  await page.waitForFunction(() => window.qsdLab.run.status === 'paused' && window.qsdLab.run.progress?.episode === 1);
  await page.getByRole('button', { name: 'Step episode', exact: true }).click();
  await page.waitForFunction(() => window.qsdLab.run.progress?.episode === 2);
  // Train goes on from there at the chosen pace; Pause stops it where it is.
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await page.waitForFunction(() => window.qsdLab.run.progress?.episode >= 4);
  await page.getByRole('button', { name: 'Pause', exact: true }).click();
  await page.waitForFunction(() => window.qsdLab.run.status === 'paused');
  const paused = await page.evaluate(() => window.qsdLab.run.progress.episode);
  assert.ok(paused >= 4 && paused < 400, `paused at ${paused}`);
  // Reset: no run, no result.
  await page.getByRole('button', { name: 'Reset', exact: true }).click();
  await page.waitForFunction(() => window.qsdLab.run.status === 'idle');
  assert.equal(await page.evaluate(() => window.qsdLab.lastResultJson), null);
  // And a Train after all that is the CLI's result.
  await goToHash(page, { ...settings, pace: 'max', episodes: '50', runs: '30' }, 2);
  await press(page, 'Train');
  const { pace, ...flags } = { ...settings, episodes: '50', runs: '30' };
  assert.equal(await page.evaluate(() => window.qsdLab.lastResultJson), cli(flags));
  assert.deepEqual(errors, []);
  await page.close();
});

test('the sweep borrows Train’s warm workers, and a Train paused for it goes on after: the CLI’s bytes', async () => {
  const settings = { ...BASE, preset: 'paper-3x3', algorithm: 'qsd', episodes: '60', runs: '30', scale: '0.1' };
  const { page, errors } = await openLab(env, hashOf(settings, 2));
  await page.getByRole('button', { name: 'Step episode', exact: true }).click();
  await page.waitForFunction(() => window.qsdLab.run.status === 'paused' && window.qsdLab.run.progress?.episode === 1);
  const before = await page.evaluate(() => window.qsdLab.trainPool);
  assert.equal(before.size, 2);
  await page.getByLabel('Scales', { exact: true }).fill('0,0.1,0.2');
  await page.getByRole('button', { name: 'Run sweep', exact: true }).click();
  await page.waitForFunction(() => window.qsdLab.sweepJson !== null, null, { timeout: 120_000 });
  assert.equal(await page.evaluate(() => window.qsdLab.sweepWorkers), 2);
  assert.equal(await page.evaluate(() => window.qsdLab.sweepRunningWorkers), 0, 'the workers were given back');
  const after = await page.evaluate(() => window.qsdLab.trainPool);
  assert.equal(after.started, before.started, 'no worker was started for the sweep');
  const { pace, ...flags } = settings;
  const sweepCli = execFileSync(process.env.QSD_BIN, ['sweep', ...Object.entries(flags).flatMap(([k, v]) => [`--${k}`, v]), '--scales', '0,0.1,0.2', '--format', 'json'], { encoding: 'utf8', maxBuffer: 64 << 20 });
  assert.equal(await page.evaluate(() => window.qsdLab.sweepJson), sweepCli.replace(/\r?\n$/, ''));
  await press(page, 'Train', 'finished', { sameRun: true });
  assert.equal(await page.evaluate(() => window.qsdLab.lastResultJson), cli(settings));
  assert.deepEqual(errors, []);
  await page.close();
});

test('dragging s trains a preview of 100 runs, drawn and labelled as one, never kept or exported; the release trains them all', async () => {
  const settings = { ...BASE, preset: 'paper-3x3', algorithm: 'qsd', episodes: '60', runs: '400', scale: '0.1' };
  const { page, errors } = await openLab(env, new URLSearchParams({ ...settings, workers: '2' }).toString());
  const box = await page.locator('#f-scale').boundingBox();
  const y = box.y + box.height / 2;
  await page.mouse.move(box.x + box.width * (0.1 / 0.3), y);
  await page.mouse.down();
  for (let i = 1; i <= 5; i++) await page.mouse.move(box.x + box.width * ((0.1 + 0.01 * i) / 0.3), y);
  await page.waitForFunction(() => window.qsdLab.run.preview && window.qsdLab.run.status === 'finished');
  const held = await page.evaluate(() => ({ run: window.qsdLab.run, label: window.qsdLab.views.currentLabel, result: window.qsdLab.lastResultJson }));
  assert.equal(held.run.config.runs, 100);
  assert.match(held.label, /^preview: .*100 of 400 runs/);
  assert.equal(held.result, null, 'a preview is no result');
  // Neither kept nor exported (the buttons clicked from script: the mouse is still down).
  await page.evaluate(() => document.getElementById('keep').click());
  assert.equal(await page.evaluate(() => window.qsdLab.keptCount), 0);
  await page.evaluate(() => document.getElementById('export-csv').click());
  await page.waitForFunction(() => document.querySelector('[role="status"]').textContent.includes('A preview is not exported'));
  await page.mouse.up();
  await page.waitForFunction(() => !window.qsdLab.run.preview && window.qsdLab.run.status === 'finished', null, { timeout: 60_000 });
  const scale = await page.evaluate(() => window.qsdLab.state.scale);
  assert.ok(scale > 0.1, `the slider moved s to ${scale}`);
  assert.equal(await page.evaluate(() => window.qsdLab.run.config.runs), 400);
  assert.equal(await page.evaluate(() => window.qsdLab.lastResultJson), cli({ ...settings, scale: String(scale) }));
  assert.deepEqual(errors, []);
  await page.close();
});
