// Run sweep trains every scale factor, fills the paper's tables, marks the
// optimum, and its JSON equals `qsd sweep --format json`.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { downloaded, launch, openLab, qsd, waitEngineReady, waitForStatus } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

test('a sweep fills the tables, marks the optimum and exports the CLI’s JSON', async () => {
  const { page, errors } = await openLab(env, 'runs=20&episodes=40');
  await page.getByLabel('Scales', { exact: true }).fill('0,0.1,0.2');
  await page.getByRole('button', { name: 'Run sweep', exact: true }).click();
  await waitForStatus(page, 'Sweep finished', 60_000);
  assert.equal(await page.locator('#sweep-success tr').count(), 3);
  assert.equal(await page.locator('#sweep-distance tr').count(), 3);
  assert.ok(await page.locator('#sweep-success tr.optimum').count() >= 1, 'the picks are marked');
  assert.equal(await page.evaluate(() => document.querySelector('progress').value), 1);

  const { text } = await downloaded(page, 'Export sweep JSON');
  const cli = qsd(['sweep', '--grid', '3x3', '--runs', '20', '--episodes', '40', '--scales', '0,0.1,0.2', '--format', 'json']);
  assert.ok(text.trimEnd() === cli.trimEnd(), 'the sweep JSON equals the CLI output');
  const { optimum_scale: optimum, balanced_scale: balanced } = JSON.parse(cli);
  const summary = await page.locator('#sweep-summary').textContent();
  assert.match(summary, new RegExp(`Fig\\. 8 rule.*s = ${optimum.toFixed(2)}`));
  assert.match(summary, new RegExp(`Balanced rule.*s = ${balanced.toFixed(2)}`));
  // Distinct column names with units; the paper's values beside ours (it tried 0, 0.1 and 0.2).
  const heads = await page.locator('#sweep-distance-head th').allTextContents();
  assert.ok(heads.includes('Total distance (cells), ours') && heads.includes('Distance low from (episode), ours'), heads.join(' | '));
  assert.equal(new Set(heads.filter((h) => h !== 'paper' && h !== 'diff')).size, heads.filter((h) => h !== 'paper' && h !== 'diff').length, 'distinct names');
  assert.deepEqual(errors, []);
  await page.close();
});

test('Cancel stops a running sweep', async () => {
  const { page } = await openLab(env, 'preset=paper-4x4&runs=20000&episodes=200');
  await page.getByRole('button', { name: 'Run sweep', exact: true }).click();
  await waitForStatus(page, 'Sweep:');
  await page.getByRole('button', { name: 'Cancel', exact: true }).click();
  await waitForStatus(page, 'Sweep cancelled');
  assert.equal(await page.locator('#sweep-success tr').count(), 0);
  await page.close();
});

test('a bad scale list is refused by the core before any work, naming Scales', async () => {
  const { page, errors } = await openLab(env, 'runs=20&episodes=40');
  const scales = page.getByLabel('Scales', { exact: true });
  for (const [text, why] of [[Array(100).fill('0.1').join(','), /give 1 to 64 scale factors, got 100/], ['0,5000', /out of range \(allowed: \[0, 1000\] \(each\)\)/], ['0,0x1', /out of range/]]) {
    await scales.fill(text);
    await page.waitForFunction(() => document.getElementById('f-scales').getAttribute('aria-invalid') === 'true');
    assert.match(await page.locator('#e-scales').textContent(), why);
    await page.getByRole('button', { name: 'Run sweep', exact: true }).click();
    assert.match(await page.locator('#status').textContent(), /Fix Scales first/);
    assert.equal(await page.evaluate(() => window.qsdLab.sweepWorkers), 0, 'no worker was started');
  }
  // A link with a bad list is refused the same way when the sweep is asked for.
  await page.goto('about:blank');
  await page.goto(`${env.url}#runs=20&scales=0,5000`);
  await waitEngineReady(page, 30_000);
  await page.getByRole('button', { name: 'Run sweep', exact: true }).click();
  await waitForStatus(page, 'The core refuses this sweep: scales: must be in [0, 1000] (each), got 5000');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'f-scales');
  assert.equal(await page.evaluate(() => window.qsdLab.sweepWorkers), 0);
  assert.deepEqual(errors, []);
  await page.close();
});
