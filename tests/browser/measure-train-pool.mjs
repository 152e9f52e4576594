// Measures (prints, never asserts) Train split over 1, 2, … workers (web/js/app/train-pool.js):
// from the Train button's pointerdown to "Finished", each worker count on a fresh page whose
// pool has warmed up, and checks the result JSON is the same bytes for every count. Then the
// time from a release of the s slider to finished curves. A speed figure, so a script beside
// the benchmarks, not a test.
//
//   node tests/browser/measure-train-pool.mjs [--preset paper-4x4] [--runs 20000] [--workers 1,2]
//        [--trains 2] [--slider-runs 1000]

import { parseArgs } from 'node:util';
import { launch, openLab } from './harness.mjs';

const { values: opts } = parseArgs({
  options: {
    preset: { type: 'string', default: 'paper-4x4' },
    runs: { type: 'string', default: '20000' },
    workers: { type: 'string', default: '1,2' },
    trains: { type: 'string', default: '2' },
    'slider-runs': { type: 'string', default: '1000' },
  },
});

/** Wait (in the page) until the pool's workers have ended their warm-up, or 20 s. */
async function settleIdle(page) {
  await page.evaluate(() => window.qsdLab.settled());
  await page.waitForTimeout(2000); // the warm-up of each worker: two small labs (warm-up.js)
}

/** Milliseconds from `start()` (run in the page) to the run having `status` 'finished'. */
async function timed(page, start) {
  return page.evaluate(`new Promise((resolve) => {
    const before = window.qsdLab.run.id;
    const t0 = performance.now();
    (${start})();
    const poll = () => {
      const run = window.qsdLab.run;
      if (run.id > before && run.status === 'finished' && !run.preview) return resolve(Math.round(performance.now() - t0));
      if (performance.now() - t0 > 600000) return resolve(null);
      setTimeout(poll, 1);
    };
    poll();
  })`);
}

const env = await launch();
try {
  const results = new Map();
  for (const n of opts.workers.split(',').map(Number)) {
    const { page, errors } = await openLab(env, `auto=0&preset=${opts.preset}&runs=${opts.runs}&workers=${n}`);
    await settleIdle(page);
    const times = [];
    for (let i = 0; i < Number(opts.trains); i++) {
      times.push(await timed(page, "() => document.getElementById('train').click()"));
      results.set(n, await page.evaluate(() => window.qsdLab.lastResultJson));
    }
    // The workers' own throughput summed (steps over each one's time inside advance()): twice
    // one worker's when two really run side by side.
    const rate = await page.evaluate(() => window.qsdLab.stepsPerSecond);
    console.log(`${opts.preset}, ${opts.runs} runs, ${n} worker(s): Train → Finished ${times.join(', ')} ms; workers' own ${(rate / 1e6).toFixed(1)} million steps/s in all`);
    if (errors.length) console.log(`errors: ${errors.join('; ')}`);
    await page.close();
  }
  const jsons = [...results.values()];
  console.log(`result JSON the same bytes for every worker count: ${jsons.every((j) => j === jsons[0])}`);

  // The s slider released at a new value: from the release (pointerup after the last input) to
  // finished curves, on the default worker count.
  for (const preset of ['paper-3x3', 'paper-4x4']) {
    const { page } = await openLab(env, `preset=${preset}&runs=${opts['slider-runs']}&scale=0.1`);
    await settleIdle(page);
    const times = [];
    for (const s of ['0.12', '0.14', '0.16']) {
      times.push(await timed(page, `() => {
        const input = document.getElementById('f-scale');
        input.dispatchEvent(new PointerEvent('pointerdown', { bubbles: true }));
        input.value = '${s}';
        input.dispatchEvent(new Event('input', { bubbles: true }));
        input.dispatchEvent(new PointerEvent('pointerup', { bubbles: true }));
        input.dispatchEvent(new Event('change', { bubbles: true }));
      }`));
    }
    const workers = await page.evaluate(() => window.qsdLab.trainPool.size);
    console.log(`${preset}, ${opts['slider-runs']} runs, ${workers} worker(s): slider release → finished curves ${times.join(', ')} ms`);
    await page.close();
  }
} finally {
  await env.close();
}
