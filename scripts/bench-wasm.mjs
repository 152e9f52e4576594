// ns per environment step of the optimised wasm core (web/pkg) under Node.
// Usage: node scripts/bench-wasm.mjs PRESET RUNS [train|lab]
//   train (default): runs one after another, the same work as the native `qsd train
//                    --threads 1`, through the `train` binding;
//   lab:             the page's `Lab`, which trains a block of runs side by side so the curves
//                    grow in whole episodes, driven as the page's worker drives it: advance()
//                    with a step budget steered towards 16 ms per call, from 200 000 steps.
import { readFile } from 'node:fs/promises';
import init, { Lab, resolve_config, train } from '../web/pkg/qsd.js';

const [preset = 'paper-3x3', runs = '1000', mode = 'train'] = process.argv.slice(2);
await init({ module_or_path: await readFile(new URL('../web/pkg/qsd_bg.wasm', import.meta.url)) });

function once() {
  // The config as `qsd train --preset P --runs N --scale 0.1` resolves it.
  const { config } = resolve_config([['preset', preset], ['runs', runs], ['scale', '0.1']]);
  const start = process.hrtime.bigint();
  let json;
  if (mode === 'lab') {
    const lab = new Lab(config);
    let budget = 200_000; // web/js/engine/worker.js: SLICE_MS and the budget's steering
    for (;;) {
      const t0 = performance.now();
      const done = lab.advance(budget);
      const dt = performance.now() - t0;
      budget = Math.max(1, Math.min(2e9, Math.round(budget * Math.min(4, Math.max(0.25, 16 / Math.max(dt, 0.25))))));
      if (done) break;
    }
    json = lab.result_json();
    lab.free();
  } else {
    json = train(config);
  }
  const ns = Number(process.hrtime.bigint() - start);
  return ns / JSON.parse(json).total_steps;
}

once(); // warm up the JIT tiers
const best = Math.min(once(), once(), once());
console.log(best.toFixed(2));
