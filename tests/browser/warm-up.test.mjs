// The worker's idle warm-up of the training loops (web/js/engine/warm-up.js): it ends without an error
// on a page left alone, and whether it has finished or is cut short by a Train, the numbers are
// exactly the CLI's (the warm-up's labs share nothing with the user's). How much faster the first
// Train is with it is a measurement (README, Speed), not a test.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openLab, qsd, waitForStatus } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

const SETTINGS = { preset: 'paper-4x4', runs: '200', scale: '0.06' };

function cliTrain() {
  const args = ['train', ...Object.entries(SETTINGS).flatMap(([k, v]) => [`--${k}`, v]), '--format', 'json'];
  return qsd(args).replace(/\n$/, '');
}

async function trainedJson(page) {
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  return (await page.evaluate(() => window.qsdLab.lastResultJson)).replace(/\n$/, '');
}

test('left alone, the worker warms its loops up to the end, and a Train then gives the CLI’s numbers', async () => {
  const { page, errors } = await openLab(env, `auto=0&${new URLSearchParams(SETTINGS)}`);
  await page.waitForFunction(() => window.qsdLab.warmUp !== null, null, { timeout: 30_000 });
  const warm = await page.evaluate(() => window.qsdLab.warmUp);
  assert.equal(warm.error, null);
  assert.equal(warm.finished, true);
  assert.equal(await trainedJson(page), cliTrain());
  assert.deepEqual(errors, []);
  await page.close();
});

test('a Train at once cuts the warm-up short or follows it, and its numbers are the CLI’s', async () => {
  const { page, errors } = await openLab(env, `auto=0&${new URLSearchParams(SETTINGS)}`);
  const json = await trainedJson(page);
  // Cut short at its next slice (a lab exists from the Train on), or finished before the Train.
  await page.waitForFunction(() => window.qsdLab.warmUp !== null, null, { timeout: 30_000 });
  const warm = await page.evaluate(() => window.qsdLab.warmUp);
  assert.equal(warm.error, null);
  assert.equal(json, cliTrain());
  assert.deepEqual(errors, []);
  await page.close();
});
