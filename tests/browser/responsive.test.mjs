// The main thread never trains: while the worker trains the paper's 4×4 experiment
// (1000 runs × 100 episodes), no main-thread task takes longer than 50 ms.

import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openLab, waitForStatus } from './harness.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

test('no main-thread task over 50 ms while the 4×4 paper experiment trains', async () => {
  const { page, errors } = await openLab(env, 'preset=paper-4x4&grid=4x4&runs=1000&scale=0.08');
  await page.evaluate(() => {
    window.__longTasks = [];
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) window.__longTasks.push(Math.round(e.duration));
    }).observe({ type: 'longtask' });
  });
  const started = Date.now();
  await page.getByRole('button', { name: 'Train', exact: true }).click();
  await waitForStatus(page, 'Finished', 60_000);
  const seconds = (Date.now() - started) / 1000;
  // Long tasks are reported only for tasks over 50 ms, so any entry is a failure.
  const longTasks = await page.evaluate(() => window.__longTasks);
  assert.deepEqual(longTasks, [], `main-thread tasks over 50 ms: ${longTasks.join(', ')} (training took ${seconds} s)`);
  assert.deepEqual(errors, []);
  console.log(`# 4x4, 1000 runs x 100 episodes in the page: ${seconds.toFixed(2)} s (incl. click and UI)`);
  await page.close();
});
