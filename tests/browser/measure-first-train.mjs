// Measures (prints, never asserts) the first Train after a page load against the next ones:
// from the Train button's pointerdown to the first curves and to "Finished", and the engine's
// own throughput (the meter's figure), each time on a fresh page (a fresh worker, whose wasm
// starts in V8's baseline tier; web/js/engine/warm-up.js warms it while idle). A speed figure, so a
// script beside the benchmarks, not a test.
//
//   node tests/browser/measure-first-train.mjs [--preset paper-4x4] [--idle 1000] [--trains 3]

import { parseArgs } from 'node:util';
import { launch, openLab } from './harness.mjs';

const { values: opts } = parseArgs({
  options: {
    preset: { type: 'string', default: 'paper-3x3' },
    idle: { type: 'string', default: '1000' },   // ms between the engine being ready and the first Train
    trains: { type: 'string', default: '3' },
  },
});
const env = await launch();
try {
  const { page, errors } = await openLab(env, `auto=0&preset=${opts.preset}`);
  await page.waitForTimeout(Number(opts.idle));
  await page.evaluate(() => document.getElementById('train').addEventListener('pointerdown', () => { window.__t0 = performance.now(); }, true));
  for (let i = 0; i < Number(opts.trains); i++) {
    await page.click('#train');
    const t = await page.evaluate(() => new Promise((resolve) => {
      const marks = { curves: null };
      const poll = () => {
        const run = window.qsdLab.run;
        const ms = Math.round(performance.now() - window.__t0);
        if (run.progress && marks.curves === null) marks.curves = ms;
        if (run.status === 'finished') return resolve({ ...marks, finished: ms, rate: window.qsdLab.stepsPerSecond });
        if (ms > 60_000) return resolve({ ...marks, finished: null, rate: 0 });
        setTimeout(poll, 1);
      };
      poll();
    }));
    const warm = await page.evaluate(() => window.qsdLab.warmUp);
    console.log(`${opts.preset} Train ${i + 1}: first curves ${t.curves} ms, Finished ${t.finished} ms, engine ${(t.rate / 1e6).toFixed(1)} million steps/s` +
      (i === 0 ? `; warm-up ${warm ? `${warm.finished ? 'finished' : 'cut short'} after ${Math.round(warm.ms)} ms` : 'not ended'}` : ''));
    await page.click('#reset');
    await page.waitForTimeout(300);
  }
  if (errors.length) console.log(`errors: ${errors.join('; ')}`);
} finally {
  await env.close();
}
