// A wasm panic in the worker is recovered: a visible message, a restarted
// worker, Train works again, and what the user had (a kept curve, the
// settings) survives.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openLab, waitForStatus } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

test('a worker crash is reported and recovered, keeping the kept curve', async () => {
  const { page } = await openLab(env, 'runs=30&scale=0.05');
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  await page.getByRole('button', { name: 'Keep', exact: true }).click();
  assert.equal(await page.evaluate(() => window.qsdLab.keptCount), 1);
  const resultBefore = await page.evaluate(() => window.qsdLab.lastResultJson);

  await page.evaluate(() => window.qsdLab.crashWorker());
  const banner = page.locator('#engine-error');
  await banner.waitFor({ state: 'visible' });
  assert.match(await banner.textContent(), /crashed/);
  assert.equal(await banner.getAttribute('role'), 'alert');
  // The worker restarts by itself and says so.
  await waitForStatus(page, 'restarted');
  assert.equal(await page.evaluate(() => window.qsdLab.engineReady), true);

  // Nothing the user had is gone.
  assert.equal(await page.evaluate(() => window.qsdLab.keptCount), 1);
  assert.match(await page.locator('#legend').textContent(), /s = 0\.05/);
  assert.equal(await page.evaluate(() => window.qsdLab.lastResultJson), resultBefore);
  assert.equal(await page.getByLabel('Scale factor s (exact)').inputValue(), '0.05');

  // And training works again, giving the same result as before the crash.
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished');
  assert.equal(await page.evaluate(() => window.qsdLab.lastResultJson), resultBefore);
  assert.equal(await page.evaluate(() => window.qsdLab.keptCount), 1);
  await page.close();
});
