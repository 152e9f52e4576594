// Measures (prints, never asserts) how busy the main thread is while the worker trains the
// paper's 4×4 experiment (1000 runs × 100 episodes): every main-thread task over 50 ms, from
// Chromium's PerformanceObserver 'longtask', and the time from Train to "Finished". A speed
// figure, so a script beside the benchmarks rather than a test: on a loaded machine a frame
// can take longer for reasons the page does not control. That the main thread never trains
// is tested without a clock, in tests/unit/main-thread.test.mjs.
//
//   node tests/browser/measure-responsive.mjs [--repeat 3]

import { parseArgs } from 'node:util';
import { launch, openLab, waitForStatus } from './harness.mjs';

const { values: opts } = parseArgs({ options: { repeat: { type: 'string', default: '3' } } });
const env = await launch();
try {
  for (let i = 0; i < Number(opts.repeat); i++) {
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
    const longTasks = await page.evaluate(() => window.__longTasks);
    const tasks = longTasks.length ? `${longTasks.join(', ')} ms` : 'none';
    console.log(`4x4, 1000 runs x 100 episodes: ${seconds.toFixed(2)} s from Train to Finished; main-thread tasks over 50 ms: ${tasks}${errors.length ? `; errors: ${errors.join('; ')}` : ''}`);
    await page.close();
  }
} finally {
  await env.close();
}
