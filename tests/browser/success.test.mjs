// The success definition as a setting: the replica presets bring `clean`, the success chart
// draws the curve it names and its caption says which, and the link carries it.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openLab, qsd, waitForStatus } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

const FLAGS = { preset: 'replica-3x3', runs: '50', scale: '0.1', seed: '3' };

function cli(extra = {}) {
  const args = ['train', ...Object.entries({ ...FLAGS, ...extra }).flatMap(([k, v]) => [`--${k}`, v]), '--format', 'json'];
  return JSON.parse(qsd(args));
}

/** The success chart's value for the current run at the last episode, as its label states it. */
async function shownSuccess(page) {
  const label = await page.locator('#chart-success').getAttribute('aria-label');
  const current = label.split(/[.;] /).find((part) => /% at the last episode/.test(part) && !part.startsWith('before'));
  assert.ok(current, `no current value in ${label}`);
  return Number(current.match(/([\d.]+)% at the last episode/)[1]);
}

test('replica-3x3 counts clean successes, says so, and switching the definition redraws from the other curve', async () => {
  const clean = cli();
  const terminated = cli({ success: 'terminated' });
  assert.equal(clean.config.success, 'clean');
  const last = (r, key) => Number((r.curves[key][99] * 100).toFixed(1));

  const { page, errors } = await openLab(env, new URLSearchParams(FLAGS).toString());
  const presets = await page.locator('#f-preset option').evaluateAll((os) => os.map((o) => o.value));
  assert.ok(presets.includes('replica-3x3') && presets.includes('replica-4x4'), presets.join(', '));
  assert.match(await page.locator('#preset-about').textContent(), /Tables III and V/);
  assert.equal(await page.locator('#f-success').inputValue(), 'clean');
  assert.match(await page.locator('#success-what').textContent(), /without touching an object/);

  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  assert.equal(await shownSuccess(page), last(clean, 'clean_success_rate'));

  await page.getByText('More settings', { exact: true }).click();
  await page.locator('#f-success').selectOption('terminated');
  await page.waitForFunction(() => location.hash.includes('success=terminated'));
  assert.doesNotMatch(await page.locator('#success-what').textContent(), /without touching/);
  // The chart reads success_rate now; after the automatic retrain its value is the CLI's.
  await page.waitForFunction(() => /Finished/.test(document.querySelector('#status')?.textContent ?? ''), null, { timeout: 30_000 });
  await page.waitForFunction((want) => document.querySelector('#chart-success').getAttribute('aria-label').includes(`${want.toFixed(1)}% at the last episode`),
    last(terminated, 'success_rate'), { timeout: 30_000 });
  assert.equal(await shownSuccess(page), last(terminated, 'success_rate'));
  assert.deepEqual(errors, []);
  await page.close();
});

test('a start of "stay" is read from the link and shown in its box', async () => {
  const { page, errors } = await openLab(env, 'preset=paper-3x3&start=stay&runs=20');
  assert.equal(await page.locator('#f-start').inputValue(), 'stay');
  await page.getByText('More settings', { exact: true }).click();
  await page.locator('#f-start').fill('nowhere');
  await page.locator('#f-start').blur();
  await page.waitForFunction(() => !document.querySelector('#e-start').hidden);
  assert.match(await page.locator('#e-start').textContent(), /none or stay/);
  assert.deepEqual(errors, []);
  await page.close();
});
