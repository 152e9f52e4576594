// The parallel sweep: scale factors split over several workers, assembled by
// the core into exactly what `qsd sweep --format json` prints.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { downloaded, launch, openLab, qsd, waitForStatus } from './harness.mjs';

let env;
before(async () => {
  env = await launch();
  // Two cores, whatever the test machine has, so the sweep really splits.
  await env.context.addInitScript(() => Object.defineProperty(Navigator.prototype, 'hardwareConcurrency', { get: () => 2 }));
});
after(async () => { await env?.close(); });

test('a sweep on 2 workers exports the CLI’s sweep JSON byte for byte', async () => {
  const { page, errors } = await openLab(env, 'runs=20&episodes=40&objects=4,7');
  await page.getByLabel('Scales', { exact: true }).fill('0,0.1,0.2');
  await page.getByRole('button', { name: 'Run sweep', exact: true }).click();
  await waitForStatus(page, 'Sweep finished', 60_000);
  assert.equal(await page.evaluate(() => window.qsdLab.sweepWorkers), 2);
  assert.equal(await page.locator('#sweep-success tr').count(), 3);
  const { text } = await downloaded(page, 'Export sweep JSON');
  const cli = qsd(['sweep', '--preset', 'paper-3x3', '--objects', '4,7', '--runs', '20', '--episodes', '40', '--scales', '0,0.1,0.2', '--format', 'json']);
  assert.ok(text.trimEnd() === cli.trimEnd(), 'the parallel sweep JSON equals the CLI output');
  assert.deepEqual(errors, []);
  await page.close();
});

test('the main thread stays responsive during a sweep and Cancel stops every worker', async () => {
  const { page } = await openLab(env, 'preset=paper-4x4&runs=20000&episodes=200');
  await page.getByRole('button', { name: 'Run sweep', exact: true }).click();
  await waitForStatus(page, 'Sweep:');
  // A main-thread task finishes promptly while the workers train.
  const ms = await page.evaluate(() => new Promise((resolve) => { const t = performance.now(); setTimeout(() => resolve(performance.now() - t), 0); }));
  assert.ok(ms < 200, `a timer waited ${ms} ms`);
  assert.equal(await page.evaluate(() => window.qsdLab.sweepWorkers), 2);
  assert.equal(await page.evaluate(() => window.qsdLab.sweepRunningWorkers), 2);
  await page.getByRole('button', { name: 'Cancel', exact: true }).click();
  await waitForStatus(page, 'Sweep cancelled');
  assert.equal(await page.evaluate(() => window.qsdLab.sweepRunningWorkers), 0, 'every sweep worker stopped its job and was given back');
  // Nothing arrives from the stopped workers afterwards.
  await new Promise((r) => setTimeout(r, 500));
  assert.match(await page.getByRole('status').textContent(), /Sweep cancelled/);
  assert.equal(await page.evaluate(() => document.querySelector('#sweep-progress').value), 0);
  assert.equal(await page.locator('#sweep-success tr').count(), 0);
  await page.close();
});
