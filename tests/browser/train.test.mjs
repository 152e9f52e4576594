// Training runs in the worker and finishes; Pause pauses; Reset resets; the
// curves are drawn; classroom mode hides the advanced controls.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openLab, statusText, waitForStatus } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

test('Train finishes and the status says Finished', async () => {
  const { page, errors } = await openLab(env, 'runs=50');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  assert.match(await statusText(page), /^Finished: 50 runs × 100 episodes/);
  const run = await page.evaluate(() => window.qsdLab.run);
  assert.equal(run.status, 'finished');
  // All 100 episodes of the success curve are numbers in [0, 1].
  const success = await page.evaluate(() => Array.from(window.qsdLab.run.curves.success_rate));
  assert.equal(success.length, 100);
  assert.ok(success.every((v) => v >= 0 && v <= 1), 'success rates are fractions');
  assert.deepEqual(errors, []);
  await page.close();
});

test('Pause stops a slow training and Train resumes it', async () => {
  // One episode round per second: slow enough to catch it mid-way.
  const { page } = await openLab(env, 'runs=20&pace=5');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Training: episode');
  await page.getByRole('button', { name: 'Pause', exact: true }).click();
  await waitForStatus(page, 'Paused: episode');
  const first = await page.evaluate(() => window.qsdLab.run.progress.episode);
  await page.waitForTimeout(700);
  assert.equal(await page.evaluate(() => window.qsdLab.run.progress.episode), first, 'no progress while paused');
  await page.getByLabel('Training pace').selectOption('max');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  await page.getByRole('button', { name: 'Reset', exact: true }).click();
  await waitForStatus(page, 'Reset');
  assert.equal(await page.evaluate(() => window.qsdLab.run.curves), null);
  await page.close();
});

test('classroom=1 keeps s, Train, the preset, Keep and the sweep, hides the rest, and labels curves plainly', async () => {
  const { page } = await openLab(env, 'classroom=1&runs=20&scale=0.05');
  assert.equal(await page.getByLabel('Learning rate α').isVisible(), false);
  assert.equal(await page.getByLabel('Runs', { exact: true }).isVisible(), false);
  assert.equal(await page.getByLabel('Seed', { exact: true }).isVisible(), false);
  assert.equal(await page.getByLabel('Scale factor s', { exact: true }).isVisible(), true);
  for (const name of ['Train', 'Pause', 'Step episode', 'Reset', 'Keep', 'Run sweep']) {
    assert.equal(await page.getByRole('button', { name, exact: true }).isVisible(), true, name);
  }
  assert.equal(await page.getByLabel('Preset', { exact: true }).isVisible(), true);
  assert.equal(await page.getByLabel('Scales', { exact: true }).isVisible(), true);
  assert.equal(await page.getByRole('button', { name: 'Export JSON', exact: true }).isVisible(), false);
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  await page.getByRole('button', { name: 'Keep', exact: true }).click();
  const kept = page.locator('#legend li span[title]').first();
  assert.equal(await kept.textContent(), 's = 0.05');
  assert.equal(await kept.getAttribute('title'), 'Q-SD, s = 0.05');
  assert.equal(await page.locator('#current-label').textContent(), 'current run: s = 0.05');
  await page.close();
});
