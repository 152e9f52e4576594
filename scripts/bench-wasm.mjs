// ns per environment step of the optimised wasm core (web/pkg) under Node.
// Usage: node scripts/bench-wasm.mjs PRESET RUNS [sweep|lab]
//   sweep (default): runs one after another, the same work as the native `qsd train`, through
//                    the `Sweep` binding with one scale factor;
//   lab:             the page's `Lab`, which trains a block of runs side by side so the curves
//                    grow episode by episode (slower per step: every episode touches another
//                    run's Q-table, out of cache).
import { readFile } from 'node:fs/promises';
import init, { Lab, Sweep, default_config } from '../web/pkg/qsd.js';

const [preset = 'paper-3x3', runs = '1000', mode = 'sweep'] = process.argv.slice(2);
await init({ module_or_path: await readFile(new URL('../web/pkg/qsd_bg.wasm', import.meta.url)) });

function once() {
  const config = { ...default_config(preset), runs: Number(runs), scale: 0.1 };
  const job = mode === 'lab' ? new Lab(config) : new Sweep(config, new Float64Array([0.1]));
  const start = process.hrtime.bigint();
  while (!job.advance(1e7)) { /* train */ }
  const ns = Number(process.hrtime.bigint() - start);
  const report = JSON.parse(job.result_json());
  job.free();
  return ns / (report.total_steps ?? report.results[0].total_steps);
}

once(); // warm up the JIT tiers
const best = Math.min(once(), once(), once());
console.log(best.toFixed(2));
